//! `modyn arrange MODEL --task FILE [--objective energy|mechanical-work|peak-power|motor-mass]
//! [--catalogue FILE] [--regeneration-efficiency E] [--top N] [--exhaustive] [--shard K/N]
//! [--merge FILES…] [--format text|json] [--out DIR]`: every order of a chain's modules its
//! `[arrangement]` rules allow, ranked by what its drives spend along the task, with their motors
//! (`design::arrangement`); parts of a search run apart and merged (`design::shards`).

use std::path::PathBuf;

use clap::ValueEnum;

use super::{TextOrJson, UserError};
use modyn::design::arrangement::{ArrangementSearch, Objective, Progress, SearchOptions, Shard, search};
use modyn::design::shards::merge;
use modyn::model::Model;
use modyn::report::arrangement::search_text;
use modyn::sizing::selection::Limits;

/// The flags of `modyn arrange`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model file (TOML, kind = "chain"); its `[arrangement]` table constrains the orders.
    pub model: PathBuf,
    /// Task file (TOML): one motion law per module, which moves with its module.
    #[arg(long)]
    pub task: PathBuf,
    /// What to rank by.
    #[arg(long, value_enum, default_value_t = ObjectiveFlag::MechanicalWork)]
    pub objective: ObjectiveFlag,
    /// Motor catalogue (TOML, the format of catalogues/motors.toml); default: the built-in one.
    #[arg(long)]
    pub catalogue: Option<PathBuf>,
    /// Share of the power flowing back into a motor that is recovered, 0 to 1 (default 0).
    #[arg(long, default_value_t = 0.0)]
    pub regeneration_efficiency: f64,
    /// How many orders to list, exact and with their motors (JSON has every order).
    #[arg(long, default_value_t = 10)]
    pub top: usize,
    /// Design every order's drives (no pruning): the whole ranking and the exact Pareto front.
    #[arg(long)]
    pub exhaustive: bool,
    /// Move the tool (the last module's frame) from the task's start pose to its goal pose, as
    /// on the model written; each order's joint motions from inverse kinematics. A task file
    /// with a [tool] table is a tool task without this flag, with the table's poses.
    #[arg(long)]
    pub cartesian: bool,
    /// Search only part K of N (1 ≤ K ≤ N; e.g. $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT);
    /// combine the parts' JSON with --merge.
    #[arg(long, conflicts_with = "merge")]
    pub shard: Option<Shard>,
    /// Combine the JSON of every part of a sharded search (written with --shard K/N --format json)
    /// instead of searching.
    #[arg(long, num_args = 1..)]
    pub merge: Vec<PathBuf>,
    /// Write arrangement.json and arrangement.txt into this directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TextOrJson::Text)]
    pub format: TextOrJson,
}

/// `--objective`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ObjectiveFlag {
    /// Σ net electrical energy of the motors chosen for the drives (copper loss, friction,
    /// transmission losses; regeneration at --regeneration-efficiency).
    Energy,
    /// Σ ∫ max(P, 0) dt over the drives: the work they deliver with no regeneration.
    MechanicalWork,
    /// The largest power any drive delivers.
    PeakPower,
    /// Σ mass of the lightest feasible motor of each drive.
    MotorMass,
}

pub fn run(a: &Args) -> anyhow::Result<()> {
    let chain = match super::load_model(&a.model)? {
        Model::Chain(c) => c,
        Model::Vehicle(v) => {
            return Err(UserError(format!(
                "{}: `modyn arrange` reorders a serial chain's modules (kind = \"chain\"); `{}` is a vehicle",
                a.model.display(),
                v.name
            ))
            .into());
        }
    };
    let task = modyn::input::task::load(&a.task, &chain)?;
    let catalogue = match a.catalogue.as_deref() {
        Some(path) => modyn::input::catalogue::load(path)?,
        None => modyn::input::builtin::catalogue(),
    };
    if a.top == 0 {
        return Err(UserError("--top 0: expected at least 1 order".into()).into());
    }
    let objective = match a.objective {
        ObjectiveFlag::Energy => Objective::Energy,
        ObjectiveFlag::MechanicalWork => Objective::MechanicalWork,
        ObjectiveFlag::PeakPower => Objective::PeakPower,
        ObjectiveFlag::MotorMass => Objective::MotorMass,
    };
    let bar = super::progress::Bar::new("orders");
    let tick = |done: u64, total: u64| bar.tick(done, total);
    let options = SearchOptions {
        objective,
        catalogue: &catalogue,
        limits: Limits::default(),
        regeneration_efficiency: a.regeneration_efficiency,
        top: a.top,
        exhaustive: a.exhaustive,
        shard: a.shard,
        progress: Some(Progress(&tick)),
        tool: task.tool.or_else(|| a.cartesian.then(|| modyn::design::cartesian::tool_move_of(&chain, &task))),
    };
    let found = if a.merge.is_empty() { search(&chain, &task, &options)? } else { merged(&a.merge)? };
    bar.finish();
    let json = modyn::report::table::json_text(&serde_json::to_value(&found)?);
    let text = search_text(&chain, &found, a.top);
    let fits = |()| found.shortfall().map_or(Ok(()), |why| Err(super::DoesNotFit(why).into()));
    let Some(dir) = a.out.as_deref() else {
        return super::emit(if a.format == TextOrJson::Json { &json } else { &text }).and_then(fits);
    };
    let staged = modyn::io::OutputDir::begin(dir)?;
    modyn::io::write_atomic(&staged.path().join("arrangement.json"), json.as_bytes())?;
    modyn::io::write_atomic(&staged.path().join("arrangement.txt"), text.as_bytes())?;
    let inputs: Vec<&std::path::Path> =
        [a.model.as_path(), a.task.as_path()].into_iter().chain(a.merge.iter().map(PathBuf::as_path)).collect();
    let mut report = text;
    for p in staged.commit(&inputs)? {
        report += &format!("wrote {}\n", p.display());
    }
    super::emit(&report).and_then(fits)
}

/// The parts' JSON, read and merged.
fn merged(files: &[PathBuf]) -> anyhow::Result<ArrangementSearch> {
    let mut parts = Vec::with_capacity(files.len());
    for f in files {
        let text = std::fs::read_to_string(f).map_err(|e| UserError(format!("{}: {e}", f.display())))?;
        let part: ArrangementSearch = serde_json::from_str(&text).map_err(|e| {
            UserError(format!(
                "{}:{}: not the JSON of `modyn arrange --shard K/N --format json`: {e}",
                f.display(),
                e.line()
            ))
        })?;
        parts.push(part);
    }
    Ok(merge(parts).map_err(|e| UserError(format!("--merge: {e}")))?)
}
