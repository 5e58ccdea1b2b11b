//! Combining the parts of an arrangement search run separately (`modyn arrange --shard K/N` in
//! N processes or a Slurm job array, then `--merge`): the union of the parts' rankings in the
//! search's own order, and the Pareto front of the union of their fronts.
//!
//! Each part ranks its orders exactly as far as its own `top` (its branch and bound designs until
//! nothing in the part can beat its `top`-th best), so the merged `top` best orders are the
//! whole search's: each of them is among its own part's `top` best.

use super::arrangement::{ArrangementSearch, pareto_front, sort};

/// Why parts cannot be merged.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MergeError {
    /// Nothing to merge.
    #[error("nothing to merge: give the JSON of every part of the search")]
    Empty,
    /// A file is not a part of a sharded search.
    #[error("part {0} is a whole search, not a part (run it with --shard K/N)")]
    NotAShard(usize),
    /// Parts of different searches.
    #[error("part {part} is from another search: {what} differs ({this} against {first})")]
    Different {
        /// The part, counting from 1 in the order given.
        part: usize,
        /// What differs.
        what: &'static str,
        /// Its value.
        this: String,
        /// The first part's.
        first: String,
    },
    /// A part is given twice, or one is missing.
    #[error("the parts must be 1 to {count} of {count}, each once; {problem}")]
    Parts {
        /// N.
        count: usize,
        /// What is wrong.
        problem: String,
    },
}

/// The whole search from all its parts (in any order).
pub fn merge(parts: Vec<ArrangementSearch>) -> Result<ArrangementSearch, MergeError> {
    let first = parts.first().ok_or(MergeError::Empty)?;
    let count = first.shard.ok_or(MergeError::NotAShard(1))?.count;
    let mut seen = vec![false; count];
    for (k, p) in parts.iter().enumerate() {
        let shard = p.shard.ok_or(MergeError::NotAShard(k + 1))?;
        let differs = |what: &'static str, this: String, first: String| {
            if this == first { Ok(()) } else { Err(MergeError::Different { part: k + 1, what, this, first }) }
        };
        differs("the model", p.model.clone(), first.model.clone())?;
        differs("the objective", format!("{:?}", p.objective), format!("{:?}", first.objective))?;
        differs(
            "the regeneration efficiency",
            p.regeneration_efficiency.to_string(),
            first.regeneration_efficiency.to_string(),
        )?;
        differs("the number of orders", p.orders_total.to_string(), first.orders_total.to_string())?;
        differs("the tool's poses", format!("{:?}", p.tool), format!("{:?}", first.tool))?;
        differs("the number of parts", shard.count.to_string(), count.to_string())?;
        if shard.index == 0 || shard.index > count || std::mem::replace(&mut seen[shard.index - 1], true) {
            return Err(MergeError::Parts {
                count,
                problem: format!("part {} is given twice or out of range", shard.index),
            });
        }
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(MergeError::Parts { count, problem: format!("part {} is missing", missing + 1) });
    }
    let (objective, regeneration_efficiency, orders_total, model, tool) =
        (first.objective, first.regeneration_efficiency, first.orders_total, first.model.clone(), first.tool);
    let sum = |f: fn(&ArrangementSearch) -> u64| parts.iter().map(f).sum::<u64>();
    let (orders_evaluated, orders_designed, orders_pruned) =
        (sum(|p| p.orders_evaluated), sum(|p| p.orders_designed), sum(|p| p.orders_pruned));
    let wall_time_s = parts.iter().map(|p| p.wall_time_s).sum();
    let pareto = pareto_front(parts.iter().flat_map(|p| p.pareto.iter().cloned()).collect());
    let mut ranking: Vec<_> = parts.into_iter().flat_map(|p| p.ranking).collect();
    sort(&mut ranking, objective);
    Ok(ArrangementSearch {
        orders_total,
        orders_evaluated,
        orders_designed,
        orders_pruned,
        objective,
        regeneration_efficiency,
        ranking,
        pareto,
        wall_time_s,
        shard: None,
        model,
        tool,
    })
}
