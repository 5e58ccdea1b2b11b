//! Point-to-point tasks for the tool: the last module's frame goes from a start pose to a goal
//! pose, and each order of the modules gets its own joint motions for it.
//!
//! The poses are the task file's `[tool]` table ([`Task::tool`]), or come from a joint-space
//! task on the chain in its file's order ([`tool_move_of`]):
//! the tool frame's origin ([`tool_pose`]) and the world direction of the last module's joint
//! axis, at the task's start and at its end. For another order ([`joint_task_for`]) the
//! joint positions that reach them come from inverse kinematics ([`inverse_kinematics_near`]:
//! damped least squares from several starts, within the travels) — the start pose first from
//! the task's own start positions, the goal first from the start's solution moved by each
//! module's own displacement, so that the file's order gets its own task back and the others
//! the solution nearest it — and every module then moves from its start to its goal
//! position with its own law and timing from the task. Unlimited rotations are taken the
//! whole turn nearest these guesses (inverse kinematics answers in (−π, π]), and where the goal's
//! solution moves a ball screw farther than its unsupported length, the goal is solved again
//! with each screw held within its length of the start. Where the order cannot point its last
//! axis along the target direction (a different module is last), the position alone is
//! reached and the search says so; where it cannot reach the position, the order is
//! infeasible, with the residual.

use crate::dynamics::chain::{
    IkSettings, IkSolution, ToolDirection, ToolTarget, Workspace, inverse_kinematics_near, tool_pose,
};
use crate::model::drive::Drive;
use crate::model::{Chain, ChainModel, JointKind};
use crate::motion::laws::{Task, ToolMove};

/// How an order reaches the tool's poses.
#[derive(Debug, Clone, PartialEq)]
pub struct Reached {
    /// The joint-space task, in the chain's own module order (motions keep their modules).
    pub task: Task,
    /// The larger position error of the two poses [m].
    pub position_error_m: f64,
    /// The larger direction error, if the direction was reached too [rad]; None if only the
    /// positions were.
    pub direction_error_rad: Option<f64>,
}

/// The tool's start and goal along `task` on `chain` as written: the last module's frame origin
/// and the world direction of its joint axis at the start and at the end.
pub fn tool_move_of(chain: &Chain, task: &Task) -> ToolMove {
    let model = ChainModel::compile(chain);
    let mut ws = Workspace::new(&model);
    let axis = chain.modules.last().expect("a chain has modules").axis;
    let mut at = |q: Vec<f64>| {
        let pose = tool_pose(&model, &mut ws, &q);
        ToolTarget {
            position_m: pose.translation,
            direction: Some(ToolDirection { tool_axis: axis, world: pose.rotation * axis }),
        }
    };
    let ends = |end: bool| -> Vec<f64> {
        (0..chain.dof())
            .map(|i| match task.motion_of(i) {
                Some(m) if end => m.to,
                Some(m) => m.from,
                None => task.initial[i],
            })
            .collect()
    };
    ToolMove { start: at(ends(false)), goal: at(ends(true)) }
}

/// `task` with each module's start and goal position replaced by the joint positions that put
/// the tool of `chain.reordered(order)` at `tool`'s poses (see the module docs), or why the
/// order cannot. Every module must move in `task` (its law and timing are kept).
pub fn joint_task_for(chain: &Chain, task: &Task, order: &[usize], tool: &ToolMove) -> Result<Reached, String> {
    if let Some(i) = (0..chain.dof()).find(|&i| task.motion_of(i).is_none()) {
        return Err(format!(
            "module `{}` has no motion in task `{}`: a tool task takes each module's law and timing from it",
            chain.modules[i].name, task.name
        ));
    }
    let reordered = chain.reordered(order);
    let model = ChainModel::compile(&reordered);
    let last_axis = reordered.modules.last().expect("a chain has modules").axis;
    let settings = IkSettings::default();
    let solve = |model: &ChainModel, target: &ToolTarget, near: &[f64]| -> Result<(IkSolution, bool), String> {
        let mut ws = Workspace::new(model);
        let with_direction = ToolTarget {
            direction: target.direction.map(|d| ToolDirection { tool_axis: last_axis, world: d.world }),
            ..*target
        };
        let full = inverse_kinematics_near(model, &mut ws, &with_direction, &settings, near);
        let (mut solution, full) = if full.converged {
            (full, true)
        } else {
            let position =
                inverse_kinematics_near(model, &mut ws, &ToolTarget { direction: None, ..*target }, &settings, near);
            if !position.converged {
                return Err(format!(
                    "the tool cannot reach ({:.4}, {:.4}, {:.4}) m: {:.3e} m away at best",
                    target.position_m.x, target.position_m.y, target.position_m.z, position.position_error_m
                ));
            }
            (position, false)
        };
        unwrap_toward(&reordered, &mut solution.q, near);
        Ok((solution, full))
    };
    // first guesses: the task's own start positions of the modules, then the start's solution
    // moved by each module's own displacement (for the file's order: the task itself)
    let motion = |j: usize| task.motion_of(order[j]).expect("every module moves");
    let guess: Vec<f64> = (0..order.len()).map(|j| motion(j).from).collect();
    let (start, start_direction) = solve(&model, &tool.start, &guess)?;
    let guess: Vec<f64> = (0..order.len()).map(|j| start.q[j] + motion(j).to - motion(j).from).collect();
    let (mut goal, mut goal_direction) = solve(&model, &tool.goal, &guess)?;
    if let Some(bounded) = screws_bounded_around(&reordered, &start.q, &goal.q)
        && let Ok(within) = solve(&ChainModel::compile(&bounded), &tool.goal, &guess)
        && within.1 >= goal_direction
    {
        (goal, goal_direction) = within;
    }
    let mut reached = task.clone();
    for (j, &module) in order.iter().enumerate() {
        let k = task.motion_of(module).map(|m| task.motions.iter().position(|x| std::ptr::eq(x, m)));
        let k = k.flatten().expect("every module moves");
        (reached.motions[k].from, reached.motions[k].to) = (start.q[j], goal.q[j]);
        reached.initial[module] = start.q[j];
    }
    let direction_error_rad = (start_direction && goal_direction)
        .then(|| start.direction_error_rad.unwrap_or(0.0).max(goal.direction_error_rad.unwrap_or(0.0)));
    Ok(Reached {
        task: reached,
        position_error_m: start.position_error_m.max(goal.position_error_m),
        direction_error_rad,
    })
}

/// Rotations without a travel of `q` moved by whole turns to lie nearest `near` (the same
/// pose): inverse kinematics returns them in (−π, π], and a move from start to goal should not
/// go the long way round, nor the file's own task come back shifted by a turn.
fn unwrap_toward(chain: &Chain, q: &mut [f64], near: &[f64]) {
    use std::f64::consts::TAU;
    for ((x, &n), module) in q.iter_mut().zip(near).zip(&chain.modules) {
        if module.kind == JointKind::Rotation && module.travel.is_none() {
            *x += TAU * ((n - *x) / TAU).round();
        }
    }
}

/// `chain` with each ball-screw module's travel narrowed to its unsupported length around its
/// start position, if the goal `goal_q` moves some screw farther than that from `start_q`;
/// None if every screw's move fits. The goal is then solved again within these travels, so that
/// an order with another solution within its screws' lengths is not called infeasible.
fn screws_bounded_around(chain: &Chain, start_q: &[f64], goal_q: &[f64]) -> Option<Chain> {
    let length = |m: &crate::model::ChainModule| match &m.drive {
        Some(Drive::BallScrew { vendor, .. }) => vendor.unsupported_length_m,
        _ => None,
    };
    let too_far =
        chain.modules.iter().enumerate().any(|(j, m)| length(m).is_some_and(|l| (goal_q[j] - start_q[j]).abs() > l));
    if !too_far {
        return None;
    }
    let mut bounded = chain.clone();
    for (j, m) in bounded.modules.iter_mut().enumerate() {
        if let Some(l) = length(m) {
            let [lo, hi] = m.travel.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]);
            m.travel = Some([lo.max(start_q[j] - l), hi.min(start_q[j] + l)]);
        }
    }
    Some(bounded)
}
