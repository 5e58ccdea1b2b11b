//! `modyn arrange`'s text: the ranking of a chain's module orders (`design::arrangement`).

use crate::design::arrangement::{ArrangementSearch, Objective};
use crate::model::Chain;

use super::table::{fmt, text_table};

/// The search as text: counts, the `top` best orders, where the file's own order ranks.
pub fn search_text(chain: &Chain, found: &ArrangementSearch, top: usize) -> String {
    let by = match found.objective {
        Objective::MechanicalWork => "mechanical work Σ ∫ max(P, 0) dt",
        Objective::PeakPower => "peak power",
    };
    let mut t = format!(
        "arrangements of `{}`: {} orders allowed of {} ({:.3} ms), ranked by {by}\n\n",
        chain.name,
        found.orders_evaluated,
        found.orders_total,
        found.wall_time_s * 1e3
    );
    let own: Vec<String> = chain.coordinate_names().iter().map(|s| s.to_string()).collect();
    let rows: Vec<Vec<String>> = found
        .ranking
        .iter()
        .enumerate()
        .take(top)
        .map(|(k, r)| {
            vec![
                (k + 1).to_string(),
                r.order.join(" "),
                fmt(r.mechanical_work_j),
                fmt(r.abs_work_j),
                fmt(r.peak_power_w),
                r.infeasible_reason
                    .clone()
                    .unwrap_or_else(|| if r.order == own { "the file's order".into() } else { String::new() }),
            ]
        })
        .collect();
    t += &text_table(&["rank", "order (base first)", "work [J]", "∫|P| [J]", "peak P [W]", "note"], &rows);
    if let Some(k) = found.ranking.iter().position(|r| r.order == own) {
        let (best, mine) = (&found.ranking[0], &found.ranking[k]);
        t += &format!(
            "\nthe file's order ({}) ranks {} of {}; the best saves {} J ({:.1} %) of its mechanical work\n",
            own.join(" "),
            k + 1,
            found.ranking.len(),
            fmt(mine.mechanical_work_j - best.mechanical_work_j),
            100.0 * (mine.mechanical_work_j - best.mechanical_work_j) / mine.mechanical_work_j
        );
    }
    t
}
