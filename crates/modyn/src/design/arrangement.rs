//! The orders of a chain's modules, ranked by the energy their drives spend along a task (seed
//! 000: "constructive optimization … minimum energy consumption through an optimal arrangement of
//! the modules"; the paper poses it and shows no result).
//!
//! Each module keeps its own geometry, body and drive wherever it sits
//! ([`Chain::reordered`]); the task's motion laws move with their modules
//! ([`Task::reordered`]). Every order the chain's `[arrangement]` rules allow is evaluated by
//! the inverse-dynamics integrals of [`crate::motion::inverse`] (exact between the laws'
//! corners) without its samples ([`crate::motion::work`]: the motions at the quadrature nodes
//! once, one RNEA per node and order), so an order's mechanical work is what `modyn inverse`
//! reports for the chain written out in that order, to ~1e-12.
//!
//! **Drives.** An order's drives are designed ([`super::drives`]: every catalogue motor checked
//! on the order's loads, the feasible one the objective prefers) when the objective needs them
//! (electrical energy, motor mass) and for the `top` orders listed under the others.
//!
//! **Branch and bound** for the electrical energy. Designing an order's drives costs far more
//! than its loads, so every order's loads come first, with an admissible lower bound on the
//! electrical energy any choice of motors can reach; orders are then designed in the order of
//! their bounds, and once `top` designed orders are below the next bound, the rest are pruned
//! (their energy cannot be lower). The bound, per drive, at the order's own quadrature nodes:
//! with g(P) = max(P, 0) − η_regen max(−P, 0), nondecreasing with slopes η_regen and 1,
//! the electrical power P_el = T ω + R I² ≥ F v + J ω ω̇ — the transmission loses in both
//! directions (F v / η motoring, F v η back-driven, both ≥ F v), friction and copper losses
//! are ≥ 0, J is the rotor (plus screw shaft) inertia — so g(P_el) ≥ g(F v) + min(J ω ω̇, 0), and
//! E ≥ ∫ g(F v) dt − J_max ∫ max(−v a, 0) dt / k², with J_max the catalogue's largest rotor
//! inertia plus the shaft's and k the transmission's load motion per motor radian. Motor mass has
//! no bound cheaper than the design: every order is designed for it.
//!
//! Orders run in parallel (rayon); the ranking does not depend on the thread count (ties are
//! broken by the mechanical work, then the order itself; the branch and bound designs in
//! batches of a fixed size).

use rayon::prelude::*;

use super::cartesian::joint_task_for;
use super::drives::{DesignPoint, DriveChoice, DriveDesign, OrderDrives, Preference, design_order, nondominated};
use crate::model::Chain;
use crate::motion::inverse::InverseError;
use crate::motion::laws::{Task, ToolMove};
use crate::motion::work::{LoadScratch, TaskNodes, loads_in_order};
use crate::sizing::catalogue::Catalogue;
use crate::sizing::chain::{SizingError, transmission_of};
use crate::sizing::selection::Limits;

/// What an order is ranked by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// Σ over the drives of the net electrical energy of the motors chosen for it.
    Energy,
    /// Σ over the drives of ∫ max(P, 0) dt: what they deliver if none recovers energy.
    #[default]
    MechanicalWork,
    /// The largest |P| of any drive.
    PeakPower,
    /// Σ of the chosen motors' masses (each drive's lightest feasible motor).
    MotorMass,
}

impl Objective {
    /// Whether every ranked order needs its drives designed.
    pub fn needs_drives(self) -> bool {
        matches!(self, Objective::Energy | Objective::MotorMass)
    }
}

/// How to search.
#[derive(Debug, Clone, Copy)]
pub struct SearchOptions<'c> {
    /// What to rank by.
    pub objective: Objective,
    /// The motors to design the drives from.
    pub catalogue: &'c Catalogue,
    /// The selection's safety factor and inertia-ratio limit.
    pub limits: Limits,
    /// Share of the power flowing back into a motor that is recovered, 0 ≤ η_regen ≤ 1.
    pub regeneration_efficiency: f64,
    /// How many of the best orders must be exact and designed (≥ 1).
    pub top: usize,
    /// Design every order (no pruning): the whole ranking and the exact Pareto front.
    pub exhaustive: bool,
    /// Search only this part of the allowed orders (for separate processes or machines; their
    /// results combine with [`super::shards::merge`]).
    pub shard: Option<Shard>,
    /// Called with (orders done, orders to do) as the search goes: first every order's loads,
    /// then the designs.
    pub progress: Option<Progress<'c>>,
    /// A tool task: every order moves the last module's frame between these poses, its joint
    /// motions from inverse kinematics ([`super::cartesian`]); None: the task's joint motions
    /// move with their modules.
    pub tool: Option<ToolMove>,
}

impl<'c> SearchOptions<'c> {
    /// Ranking by `objective` with motors from `catalogue`: the default limits, no
    /// regeneration, the best 10 exact, pruning, the whole search, no progress, the task's
    /// joint motions.
    pub fn new(objective: Objective, catalogue: &'c Catalogue) -> SearchOptions<'c> {
        SearchOptions {
            objective,
            catalogue,
            limits: Limits::default(),
            regeneration_efficiency: 0.0,
            top: 10,
            exhaustive: false,
            shard: None,
            progress: None,
            tool: None,
        }
    }
}

/// A progress callback (see [`SearchOptions::progress`]); called from the worker threads.
#[derive(Clone, Copy)]
pub struct Progress<'a>(pub &'a (dyn Fn(u64, u64) + Sync));

impl std::str::FromStr for Shard {
    type Err = String;

    /// `K/N`, whole numbers with 1 ≤ K ≤ N.
    fn from_str(text: &str) -> Result<Shard, String> {
        let bad = || format!("`{text}`: expected K/N with whole numbers 1 <= K <= N");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if index == 0 || index > count { Err(bad()) } else { Ok(Shard { index, count }) }
    }
}

impl std::fmt::Debug for Progress<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Progress(..)")
    }
}

/// Part `index` of `count` (1 ≤ index ≤ count) of a search: the allowed orders whose position in
/// the lexicographic enumeration is ≡ index − 1 (mod count), so that each part gets orders from
/// the whole range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    /// Which part, from 1.
    pub index: usize,
    /// How many parts.
    pub count: usize,
}

/// One order and its figures.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Ranked {
    /// Module names, base first.
    pub order: Vec<String>,
    /// Σ_i ∫ max(τ_i q̇_i, 0) dt [J].
    pub mechanical_work_j: f64,
    /// Σ_i ∫ |τ_i q̇_i| dt [J].
    pub abs_work_j: f64,
    /// max_i max_t |τ_i q̇_i| [W].
    pub peak_power_w: f64,
    /// The branch and bound's lower bound on the electrical energy (see the module docs) [J].
    pub electrical_energy_bound_j: f64,
    /// Σ net electrical energy of the chosen motors, if designed and every drive's is computed [J].
    pub electrical_energy_j: Option<f64>,
    /// Σ mass of the chosen motors, if designed and every mass is known [kg].
    pub motor_mass_kg: Option<f64>,
    /// Whether every drive has a feasible motor; None if the drives were not designed.
    pub feasible: Option<bool>,
    /// Each module's motor, base first; None if the drives were not designed.
    pub motors: Option<Vec<DriveChoice>>,
    /// The order's own Pareto front of motor choices (energy against mass); empty if not designed.
    #[serde(skip)]
    pub design_front: Vec<DesignPoint>,
    /// With a tool task: the larger position error of the tool's start and goal poses [m].
    pub tool_position_error_m: Option<f64>,
    /// With a tool task: the larger direction error of the last axis, if the order reaches the
    /// directions too (None: the positions only) [rad].
    pub tool_direction_error_rad: Option<f64>,
    /// Why the order cannot do the task (a move beyond a module's travel, a tool pose out of
    /// reach), if it cannot.
    pub infeasible_reason: Option<String>,
    /// Each module's joint axis (in its joint frame), base first, when the `[arrangement]`
    /// lets some module be mounted with another; None otherwise.
    pub axes: Option<Vec<[f64; 3]>>,
    /// Where the order is in the search's own enumeration (for the search; not serialized).
    #[serde(skip)]
    pub index: usize,
}

/// The axes of the modules of `order` on `chain`, if `wanted`.
fn axes_of(chain: &Chain, order: &[usize], wanted: bool) -> Option<Vec<[f64; 3]>> {
    wanted.then(|| order.iter().map(|&m| chain.modules[m].axis.into()).collect())
}

impl Ranked {
    /// An order with no figures yet.
    fn unranked(chain: &Chain, order: &[usize]) -> Ranked {
        Ranked {
            order: order.iter().map(|&i| chain.modules[i].name.clone()).collect(),
            mechanical_work_j: f64::INFINITY,
            abs_work_j: f64::INFINITY,
            peak_power_w: f64::INFINITY,
            electrical_energy_bound_j: f64::INFINITY,
            electrical_energy_j: None,
            motor_mass_kg: None,
            feasible: None,
            motors: None,
            design_front: Vec::new(),
            tool_position_error_m: None,
            tool_direction_error_rad: None,
            infeasible_reason: None,
            axes: None,
            index: 0,
        }
    }

    /// An order that cannot do the task, and why.
    fn infeasible(chain: &Chain, order: &[usize], reason: String) -> Ranked {
        Ranked { feasible: Some(false), infeasible_reason: Some(reason), ..Ranked::unranked(chain, order) }
    }

    /// The value ranked by; +∞ for an order that cannot be ranked by it.
    fn value(&self, objective: Objective) -> f64 {
        let designed =
            |v: Option<f64>| if self.feasible == Some(true) { v.unwrap_or(f64::INFINITY) } else { f64::INFINITY };
        match objective {
            Objective::MechanicalWork => self.mechanical_work_j,
            Objective::PeakPower => self.peak_power_w,
            Objective::Energy => designed(self.electrical_energy_j),
            Objective::MotorMass => designed(self.motor_mass_kg),
        }
    }

    fn with_drives(&mut self, drives: OrderDrives) {
        self.electrical_energy_j = drives.electrical_energy_j;
        self.motor_mass_kg = drives.motor_mass_kg;
        self.feasible = Some(drives.feasible);
        self.motors = Some(drives.drives);
        self.design_front = drives.pareto;
    }
}

/// A point of the Pareto front: no other design (order and motors) of those searched needs
/// both less energy and less motor mass.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ParetoPoint {
    /// Module names, base first.
    pub order: Vec<String>,
    /// Its energy, mass and motors (base first).
    #[serde(flatten)]
    pub design: DesignPoint,
}

/// The points no other beats in both energy and mass, by increasing energy (ties: by order).
pub(super) fn pareto_front(points: Vec<ParetoPoint>) -> Vec<ParetoPoint> {
    nondominated(points, |p| &p.design, |p| (p.order.clone(), p.design.motors.clone()))
}

/// A finished search.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ArrangementSearch {
    /// Every order of the modules: n! for n modules, or Σ n!/(n − k)! over the size rule's k.
    pub orders_total: u64,
    /// The orders the rules allow, each evaluated (loads and work).
    pub orders_evaluated: u64,
    /// The orders whose drives were designed.
    pub orders_designed: u64,
    /// The orders the branch and bound did not design: their bound is above the `top`-th
    /// designed order's energy.
    pub orders_pruned: u64,
    /// What the ranking is by.
    pub objective: Objective,
    /// η_regen used.
    pub regeneration_efficiency: f64,
    /// Ranked orders best first (by the objective, then the mechanical work, then the names);
    /// orders the objective cannot rank (not designed, no feasible motor, out of travel) last.
    pub ranking: Vec<Ranked>,
    /// Electrical energy against total motor mass over the designed feasible orders: the
    /// orders no other beats in both, by increasing energy.
    pub pareto: Vec<ParetoPoint>,
    /// Wall time of the search [s].
    pub wall_time_s: f64,
    /// The part of the search this is, if it is one; None for a whole (or merged) search.
    pub shard: Option<Shard>,
    /// The model's name.
    pub model: String,
    /// For a tool task, the poses every order's tool moves between; None for a joint-space task.
    pub tool: Option<ToolMove>,
}

impl ArrangementSearch {
    /// Why no order answers the search, if none does: every order cannot do the task (out of
    /// travel, a tool pose out of reach), or, ranking by the motors, none has a feasible motor
    /// for every drive. None for a part of a sharded search (the others may have one).
    pub fn shortfall(&self) -> Option<String> {
        if self.shard.is_some() {
            return None;
        }
        if let Some(first) = self.ranking.first().filter(|_| self.ranking.iter().all(|r| r.infeasible_reason.is_some()))
        {
            return Some(format!(
                "no order of the modules can do the task; {} (order {})",
                first.infeasible_reason.as_deref().unwrap_or(""),
                first.order.join(" ")
            ));
        }
        if self.objective.needs_drives() && !self.ranking.iter().any(|r| r.feasible == Some(true)) {
            return Some("no order has a catalogue motor that passes every check for each of its drives".into());
        }
        None
    }
}

/// Why a search could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ArrangementError {
    /// No order keeps the `[arrangement]` rules.
    #[error("no order of the {0} modules keeps the model's [arrangement] rules")]
    NoOrder(usize),
    /// Too many modules to enumerate.
    #[error("{0} modules have {0}! orders; the search enumerates at most {MAX_MODULES} modules")]
    TooMany(usize),
    /// The task does not fit the chain (other than by travel, which makes an order infeasible).
    #[error(transparent)]
    Inverse(#[from] InverseError),
    /// A drive could not be sized (a bad transmission or screw in the model).
    #[error(transparent)]
    Sizing(#[from] SizingError),
    /// An order reached the tool's poses once and not again (cannot happen: inverse kinematics
    /// is deterministic).
    #[error("{0}")]
    Tool(String),
    /// An option out of range.
    #[error("`{name}` = {value}; expected {expected}")]
    Option {
        /// The option.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

/// The most modules whose orders are enumerated (10! = 3 628 800).
pub const MAX_MODULES: usize = 10;

/// Orders designed together by the branch and bound: fixed, so that what is pruned does not
/// depend on the thread count.
const DESIGN_BATCH: usize = 4;

/// Every order (module indices, base first) that `chain`'s rules allow, in lexicographic
/// order: of all the modules, or — with a size rule — of every k of them, k_min ≤ k ≤ k_max.
pub fn allowed_orders(chain: &Chain) -> Vec<Vec<usize>> {
    let n = chain.dof();
    let [lo, hi] = chain.arrangement.size.unwrap_or([n, n]);
    let mut out = Vec::new();
    for k in lo..=hi {
        let mut order = Vec::with_capacity(k);
        let mut used = vec![false; n];
        extend(chain, k, &mut order, &mut used, &mut out);
    }
    out
}

/// The number of orders of k of n modules, summed over the size rule's k (n! without one).
pub fn orders_total(chain: &Chain) -> u64 {
    let n = chain.dof() as u64;
    let [lo, hi] = chain.arrangement.size.unwrap_or([chain.dof(), chain.dof()]);
    (lo as u64..=hi as u64).map(|k| (n - k + 1..=n).product::<u64>()).sum()
}

/// Depth-first: every allowed completion of `order` to length `k`, in lexicographic order.
fn extend(chain: &Chain, k: usize, order: &mut Vec<usize>, used: &mut [bool], out: &mut Vec<Vec<usize>>) {
    if order.len() == k {
        if chain.arrangement.allows(order) {
            out.push(order.clone());
        }
        return;
    }
    for m in 0..used.len() {
        if !used[m] {
            used[m] = true;
            order.push(m);
            extend(chain, k, order, used, out);
            order.pop();
            used[m] = false;
        }
    }
}

/// Evaluates one order: each drive's load along the task with the modules in that order
/// ([`loads_in_order`]), summed, and the bound on its electrical energy; `rotor_bound[m]` is
/// module m's J_max / k² (see the module docs).
pub fn evaluate(
    chain: &Chain,
    task: &Task,
    nodes: &TaskNodes,
    order: &[usize],
    scratch: &mut LoadScratch,
    rotor_bound: &[f64],
    regeneration_efficiency: f64,
) -> Result<Ranked, ArrangementError> {
    let mut ranked = Ranked::unranked(chain, order);
    match loads_in_order(chain, task, nodes, order, scratch) {
        Ok(()) => {}
        Err(InverseError::OutOfTravel { problem, .. }) => return Ok(Ranked::infeasible(chain, order, problem)),
        Err(e) => return Err(e.into()),
    }
    let s = scratch.drives.iter().map(|d| &d.summary);
    ranked.mechanical_work_j = s.clone().map(|s| s.positive_work_j).sum();
    // ∫|P| = 2 ∫max(P, 0) − ∫P
    ranked.abs_work_j = s.clone().map(|s| 2.0 * s.positive_work_j - s.net_work_j).sum();
    ranked.peak_power_w = s.map(|s| s.peak_abs_power_w).fold(0.0, f64::max);
    ranked.electrical_energy_bound_j = scratch
        .drives
        .iter()
        .zip(order)
        .map(|(d, &m)| {
            let (positive, net) = (d.summary.positive_work_j, d.summary.net_work_j);
            let braking: f64 =
                d.quadrature.iter().map(|n| n.node.weight_s * (-n.speed * n.acceleration).max(0.0)).sum();
            positive - regeneration_efficiency * (positive - net) - rotor_bound[m] * braking
        })
        .sum();
    Ok(ranked)
}

/// Module m's J_max / k² for the bound: the catalogue's largest rotor inertia plus a ball
/// screw's shaft, over the transmission's (load motion per motor radian)², the largest over the
/// module's transmission choices; 0 without a drive.
fn rotor_bounds(chain: &Chain, catalogue: &Catalogue) -> Result<Vec<f64>, ArrangementError> {
    let rotor = catalogue.motors.iter().filter_map(|m| m.rotor_inertia_kg_m2).fold(0.0, f64::max);
    (0..chain.dof())
        .map(|i| {
            if chain.modules[i].drive.is_none() {
                return Ok(0.0);
            }
            // the largest over the transmissions the module may have
            let m = &chain.modules[i];
            let mut largest = 0.0f64;
            for d in m.drive.iter().chain(&m.drive_choices) {
                let mut variant = chain.clone();
                variant.modules[i].drive = Some(*d);
                let k = transmission_of(&variant, i)?.load_per_motor_radian();
                largest = largest.max((rotor + crate::sizing::chain::shaft_inertia_of(&variant, i)?) / (k * k));
            }
            Ok(largest)
        })
        .collect()
}

/// Ranks every order of `chain`'s modules that its rules allow, by `options.objective`, along
/// `task`.
///
/// ```
/// use modyn::design::arrangement::{Objective, SearchOptions, search};
/// let arm = modyn::input::builtin::trttr_demining(); // v1 pinned on the base: 4! orders
/// let task = modyn::input::task::load("../../tasks/trttr-demining.toml".as_ref(), &arm).unwrap();
/// let catalogue = modyn::input::builtin::catalogue();
/// let options = SearchOptions { top: 3, ..SearchOptions::new(Objective::MechanicalWork, &catalogue) };
/// let found = search(&arm, &task, &options).unwrap();
/// assert_eq!((found.orders_total, found.orders_evaluated), (120, 24));
/// assert!(found.ranking[0].mechanical_work_j <= found.ranking[23].mechanical_work_j);
/// assert!(found.ranking[0].motors.is_some() && found.ranking[3].motors.is_none()); // the top 3 designed
/// ```
pub fn search(chain: &Chain, task: &Task, options: &SearchOptions) -> Result<ArrangementSearch, ArrangementError> {
    let n = chain.dof();
    if n > MAX_MODULES {
        return Err(ArrangementError::TooMany(n));
    }
    let regen = options.regeneration_efficiency;
    if !(0.0..=1.0).contains(&regen) {
        return Err(ArrangementError::Option {
            name: "regeneration_efficiency",
            value: regen,
            expected: "a share between 0 and 1",
        });
    }
    let top = options.top.max(1);
    let started = std::time::Instant::now();
    let allowed = allowed_orders(chain);
    if allowed.is_empty() {
        return Err(ArrangementError::NoOrder(n));
    }
    // every order on every mounting (the allowed axes' combinations)
    let mountings = chain.arrangement.mountings(chain);
    let mut orders: Vec<(usize, Vec<usize>)> =
        (0..mountings.len()).flat_map(|v| allowed.iter().map(move |o| (v, o.clone()))).collect();
    if let Some(shard) = options.shard {
        if shard.index == 0 || shard.index > shard.count {
            return Err(ArrangementError::Option {
                name: "shard",
                value: shard.index as f64,
                expected: "a part K of N parts with 1 <= K <= N",
            });
        }
        orders = orders.into_iter().skip(shard.index - 1).step_by(shard.count).collect();
    }
    let nodes = TaskNodes::new(task);
    let rotor_bound =
        if options.objective == Objective::Energy { rotor_bounds(chain, options.catalogue)? } else { vec![0.0; n] };
    let done = std::sync::atomic::AtomicU64::new(0);
    let tick = |total: u64| {
        let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        if let Some(Progress(f)) = options.progress {
            f(k, total);
        }
    };
    let total = orders.len() as u64;
    let mut ranking: Vec<Ranked> = orders
        .par_iter()
        .enumerate()
        .map_init(LoadScratch::default, |scratch, (k, (v, o))| {
            let chain = &mountings[*v];
            let r = match options.tool.map(|t| joint_task_for(chain, task, o, &t)) {
                None => evaluate(chain, task, &nodes, o, scratch, &rotor_bound, regen),
                Some(Err(reason)) => Ok(Ranked::infeasible(chain, o, reason)),
                Some(Ok(reached)) => {
                    let own = TaskNodes::new(&reached.task);
                    evaluate(chain, &reached.task, &own, o, scratch, &rotor_bound, regen).map(|r| Ranked {
                        tool_position_error_m: Some(reached.position_error_m),
                        tool_direction_error_rad: reached.direction_error_rad,
                        ..r
                    })
                }
            };
            tick(total);
            r.map(|r| Ranked { index: k, axes: axes_of(chain, o, mountings.len() > 1), ..r })
        })
        .collect::<Result<_, _>>()?;
    done.store(0, std::sync::atomic::Ordering::Relaxed);
    let drive_design = DriveDesign {
        catalogue: options.catalogue,
        limits: options.limits,
        regeneration_efficiency: regen,
        preference: if options.objective == Objective::MotorMass { Preference::Mass } else { Preference::Energy },
    };
    let design = |k: usize| -> Result<OrderDrives, ArrangementError> {
        let mut scratch = LoadScratch::default();
        let (v, order) = &orders[k];
        let chain = &mountings[*v];
        let Some(tool) = options.tool else {
            loads_in_order(chain, task, &nodes, order, &mut scratch)?;
            return Ok(design_order(chain, order, &nodes, &scratch.drives, &drive_design)?);
        };
        // the same joint task the order was evaluated with (inverse kinematics is deterministic)
        let reached = joint_task_for(chain, task, order, &tool).map_err(ArrangementError::Tool)?;
        let own = TaskNodes::new(&reached.task);
        loads_in_order(chain, &reached.task, &own, order, &mut scratch)?;
        Ok(design_order(chain, order, &own, &scratch.drives, &drive_design)?)
    };
    let movable: Vec<usize> = (0..ranking.len()).filter(|&k| ranking[k].infeasible_reason.is_none()).collect();
    let objective = options.objective;
    let mut designed = 0u64;
    if objective.needs_drives() {
        // best bound first; motor mass has no bound (0 for all), so its order is the file's
        let mut queue = movable.clone();
        let bounds: Vec<f64> = ranking
            .iter()
            .map(|r| if objective == Objective::Energy { r.electrical_energy_bound_j } else { 0.0 })
            .collect();
        let bound = |k: usize| bounds[k];
        queue.sort_by(|&a, &b| bound(a).total_cmp(&bound(b)).then(a.cmp(&b)));
        let mut best: Vec<f64> = Vec::new(); // the designed orders' values, ascending
        for batch in queue.chunks(DESIGN_BATCH) {
            if !options.exhaustive && best.len() >= top && bound(batch[0]) > best[top - 1] {
                break;
            }
            let results: Vec<OrderDrives> = batch
                .par_iter()
                .map(|&k| {
                    let d = design(k);
                    tick(queue.len() as u64);
                    d
                })
                .collect::<Result<_, _>>()?;
            for (&k, drives) in batch.iter().zip(results) {
                ranking[k].with_drives(drives);
                let v = ranking[k].value(objective);
                best.insert(best.partition_point(|&x| x <= v), v);
                designed += 1;
            }
        }
    }
    sort(&mut ranking, objective);
    if !objective.needs_drives() {
        // the listed orders get their drives
        let listed: Vec<usize> =
            (0..ranking.len().min(top)).filter(|&r| ranking[r].infeasible_reason.is_none()).collect();
        let ks: Vec<usize> = listed.iter().map(|&r| ranking[r].index).collect();
        let results: Vec<OrderDrives> = ks.par_iter().map(|&k| design(k)).collect::<Result<_, _>>()?;
        for (&r, drives) in listed.iter().zip(results) {
            ranking[r].with_drives(drives);
            designed += 1;
        }
    }
    let pruned = if objective.needs_drives() { movable.len() as u64 - designed } else { 0 };
    Ok(ArrangementSearch {
        orders_total: orders_total(chain) * mountings.len() as u64,
        orders_evaluated: orders.len() as u64,
        orders_designed: designed,
        orders_pruned: pruned,
        objective,
        regeneration_efficiency: regen,
        pareto: pareto(&ranking),
        ranking,
        wall_time_s: started.elapsed().as_secs_f64(),
        shard: options.shard,
        model: chain.name.clone(),
        tool: options.tool,
    })
}

/// Best first by `objective`, then the mechanical work, then the names (a total order).
pub(super) fn sort(ranking: &mut [Ranked], objective: Objective) {
    ranking.sort_by(|a, b| {
        (a.value(objective).total_cmp(&b.value(objective)))
            .then(a.mechanical_work_j.total_cmp(&b.mechanical_work_j))
            .then_with(|| a.order.cmp(&b.order))
            .then_with(|| {
                let flat = |r: &Ranked| r.axes.iter().flatten().flatten().copied().collect::<Vec<f64>>();
                flat(a)
                    .iter()
                    .zip(flat(b).iter())
                    .map(|(x, y)| x.total_cmp(y))
                    .find(|o| o.is_ne())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
    });
}

/// The designs (an order and a feasible motor per drive) that no other designed one beats in
/// both electrical energy and motor mass, by increasing energy: the orders' own fronts merged.
fn pareto(ranking: &[Ranked]) -> Vec<ParetoPoint> {
    pareto_front(
        ranking
            .iter()
            .flat_map(|r| r.design_front.iter().map(|p| ParetoPoint { order: r.order.clone(), design: p.clone() }))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permutations_are_every_order_once_and_rules_filter_them() {
        let mut arm = crate::input::builtin::chain("trttr.toml").unwrap();
        let all = allowed_orders(&arm);
        assert_eq!(all.len(), 120);
        let mut unique = all.clone();
        unique.dedup();
        assert_eq!(unique.len(), 120, "lexicographic, so no repeats");
        arm.arrangement.fixed = vec![(0, 0)];
        assert_eq!(allowed_orders(&arm).len(), 24);
        arm.arrangement.adjacent = vec![(2, 3)];
        let kept = allowed_orders(&arm);
        assert_eq!(kept.len(), 12); // 3! orders of {q2, (q3 q4), q5} × 2 within the pair
        assert!(kept.iter().all(|o| o[0] == 0 && arm.arrangement.allows(o)));
        // 2 or 3 of the 5 modules, v1 on the base: 4 pairs (v1, x) and 4 · 3 triples, of the
        // 5 · 4 + 5 · 4 · 3 = 80 orders of 2 or 3 modules
        arm.arrangement.adjacent.clear();
        arm.arrangement.size = Some([2, 3]);
        let some = allowed_orders(&arm);
        assert_eq!((some.len(), orders_total(&arm)), (16, 80));
        assert!(some.iter().all(|o| o[0] == 0 && (2..=3).contains(&o.len())));
        assert!(some.windows(2).all(|w| w[0].len() < w[1].len() || w[0] < w[1]), "by size, then lexicographic");
    }
}
