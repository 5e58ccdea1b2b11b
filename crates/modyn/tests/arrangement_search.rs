//! The arrangement search's branch and bound against the exhaustive search, on random module
//! sets: the same best orders with the same energies, and a bound that never exceeds an order's
//! electrical energy (admissible). Also: the Pareto front is not dominated by any design the
//! exhaustive search saw.

use modyn::design::arrangement::{ArrangementSearch, Objective, SearchOptions, search};
use modyn::input::SourceFile;
use modyn::model::drive::{Drive, ScrewGeometry, VendorData};
use modyn::model::{Body, Chain, ChainModule, JointKind};
use modyn::motion::laws::Task;
use modyn::samples::SplitMix64;
use modyn::sizing::catalogue::Catalogue;
use nalgebra::{Matrix3, Rotation3, Vector3};

/// A chain of `n` modules with random geometry, bodies and drives (a gearbox of ratio 10-100 on
/// a rotation, a ball screw of lead 5-20 mm on a translation), and a task moving every module.
fn random_set(seed: u64, n: usize) -> (Chain, Task) {
    let mut r = SplitMix64(seed);
    let mut u = move || 0.5 * (r.sym() + 1.0); // [0, 1)
    let axes = [Vector3::x(), Vector3::y(), Vector3::z()];
    let modules: Vec<ChainModule> = (0..n)
        .map(|i| {
            let kind = if u() < 0.4 { JointKind::Translation } else { JointKind::Rotation };
            let mass = 0.5 + 3.0 * u();
            let drive = match kind {
                JointKind::Rotation => Drive::Gearbox { ratio: 10.0 + 90.0 * u(), efficiency: 0.7 + 0.25 * u() },
                JointKind::Translation => Drive::BallScrew {
                    geometry: ScrewGeometry {
                        lead_m: 0.005 + 0.015 * u(),
                        pitch_diameter_m: 0.016,
                        ball_diameter_m: 0.003175,
                        contact_angle_rad: 45f64.to_radians(),
                        rolling_friction_m: 1e-5,
                        bearing_efficiency: 0.95,
                    },
                    vendor: VendorData { unsupported_length_m: Some(0.5), ..VendorData::default() },
                    guide_friction: 0.02,
                },
            };
            ChainModule {
                name: format!("m{i}"),
                kind,
                axis: axes[(u() * 3.0) as usize % 3],
                placement_m: Vector3::new(0.2 * u() - 0.1, 0.2 * u(), 0.05 + 0.2 * u()),
                placement_rotation: Rotation3::from_euler_angles(0.3 * u(), 0.3 * u(), 0.3 * u()),
                body: Body {
                    mass_kg: mass,
                    com_m: Vector3::new(0.05 * u(), 0.05 * u(), 0.05 * u()),
                    inertia_kg_m2: Matrix3::from_diagonal(&Vector3::new(0.01, 0.012, 0.015)) * mass,
                },
                drive: Some(drive),
                drive_choices: Vec::new(),
                joint_friction: Default::default(),
                travel: None,
            }
        })
        .collect();
    let chain = Chain {
        name: format!("random-{seed}"),
        modules,
        gravity_m_s2: Vector3::new(0.0, 0.0, -9.81),
        operating_point: None,
        arrangement: Default::default(),
    };
    let mut toml = String::from("duration_s = 2.0\n");
    for m in &chain.modules {
        let to = if m.kind == JointKind::Translation { 0.05 + 0.1 * u() } else { 0.3 + 0.7 * u() };
        let law = if u() < 0.5 { "law = \"quintic\"" } else { "law = \"trapezoid\"\naccel_fraction = 0.3" };
        toml += &format!(
            "[[motions]]\nmodule = \"{}\"\n{law}\nfrom = 0.0\nto = {to}\nstart_s = {}\nmove_s = 1.5\n",
            m.name,
            0.4 * u()
        );
    }
    let task = modyn::input::task::parse(&SourceFile::from_bytes("random.toml", toml).unwrap(), &chain).unwrap();
    (chain, task)
}

fn run(chain: &Chain, task: &Task, catalogue: &Catalogue, exhaustive: bool, regen: f64) -> ArrangementSearch {
    let options = SearchOptions {
        regeneration_efficiency: regen,
        top: 3,
        exhaustive,
        ..SearchOptions::new(Objective::Energy, catalogue)
    };
    search(chain, task, &options).unwrap()
}

#[test]
fn branch_and_bound_finds_the_exhaustive_searchs_best_orders() {
    let catalogue = modyn::input::builtin::catalogue();
    let (mut pruned_total, mut designed_total, mut ranked) = (0, 0, 0);
    for seed in 0..8u64 {
        let n = 3 + (seed % 2) as usize; // 6 and 24 orders
        let regen = if seed % 3 == 0 { 0.6 } else { 0.0 };
        let (chain, task) = random_set(seed, n);
        let all = run(&chain, &task, &catalogue, true, regen);
        let bb = run(&chain, &task, &catalogue, false, regen);
        assert_eq!(all.orders_pruned, 0);
        assert_eq!(all.orders_designed, all.orders_evaluated);
        // the bound is admissible: never above the energy of any designed order
        for r in &all.ranking {
            if let Some(e) = r.electrical_energy_j {
                assert!(
                    r.electrical_energy_bound_j <= e * (1.0 + 1e-12),
                    "seed {seed}: bound {} > {e}",
                    r.electrical_energy_bound_j
                );
            }
        }
        // the same best orders, with the same figures, as far as they are ranked by energy
        let best = |s: &ArrangementSearch| -> Vec<(Vec<String>, Option<f64>)> {
            s.ranking
                .iter()
                .take(3)
                .filter(|r| r.electrical_energy_j.is_some())
                .map(|r| (r.order.clone(), r.electrical_energy_j))
                .collect()
        };
        assert_eq!(best(&bb), best(&all), "seed {seed}");
        ranked += best(&all).len();
        pruned_total += bb.orders_pruned;
        designed_total += bb.orders_designed;
        // the Pareto front: no design the exhaustive search saw beats a point in both figures
        for p in &all.pareto {
            for r in all.ranking.iter().filter(|r| r.feasible == Some(true)) {
                if let (Some(e), Some(m)) = (r.electrical_energy_j, r.motor_mass_kg) {
                    assert!(
                        !(e < p.design.electrical_energy_j && m < p.design.motor_mass_kg),
                        "seed {seed}: {:?} dominates {:?}",
                        r.order,
                        p.order
                    );
                }
            }
        }
    }
    println!(
        "branch and bound: {designed_total} orders designed, {pruned_total} pruned; {ranked} best orders compared"
    );
    assert!(ranked >= 8, "the random sets must have feasible orders to compare ({ranked})");
}

/// Inertia matching: a pure-inertia load J_L (a turntable about the vertical, so no gravity
/// torque) accelerated by a motor of rotor inertia J_M through a lossless gearbox of ratio r
/// needs T = (J_M r + J_L / r) q̈, least at r* = √(J_L / J_M). With a winding resistance large
/// enough that copper loss dominates the energy, the search's joint choice of ratio and motor
/// must take the listed ratio nearest r* (the list is geometric, so nearest in log), and its
/// copper loss must be the closed form R / k_T² (J_M r + J_L / r)² ∫ q̈² dt, with ∫ q̈² dt =
/// 120/7 for a quintic move of 1 rad in 1 s.
#[test]
fn the_ratio_chosen_with_the_motor_is_the_inertia_matching_one() {
    let (j_load, j_motor, k_t, r_ohm): (f64, f64, f64, f64) = (0.01, 1e-6, 0.01, 100.0);
    let matched = (j_load / j_motor).sqrt(); // 100
    let ratios: Vec<f64> = (0..8).map(|k| 25.0 * 2f64.sqrt().powi(k)).collect(); // 25 … 283, steps of √2
    let turntable = ChainModule {
        name: "turntable".into(),
        kind: JointKind::Rotation,
        axis: Vector3::z(),
        placement_m: Vector3::zeros(),
        placement_rotation: Rotation3::identity(),
        body: Body {
            mass_kg: 1.0,
            com_m: Vector3::zeros(),
            inertia_kg_m2: Matrix3::from_diagonal(&Vector3::new(0.02, 0.02, j_load)),
        },
        drive: Some(Drive::Gearbox { ratio: ratios[0], efficiency: 1.0 }),
        drive_choices: ratios[1..].iter().map(|&ratio| Drive::Gearbox { ratio, efficiency: 1.0 }).collect(),
        joint_friction: Default::default(),
        travel: None,
    };
    let chain = Chain {
        name: "turntable".into(),
        modules: vec![turntable],
        gravity_m_s2: Vector3::new(0.0, 0.0, -9.81),
        operating_point: None,
        arrangement: Default::default(),
    };
    let task_text = "duration_s = 1.0\n[[motions]]\nmodule = \"turntable\"\nlaw = \"quintic\"\nfrom = 0.0\nto = 1.0\nstart_s = 0.0\nmove_s = 1.0\n";
    let task = modyn::input::task::parse(&SourceFile::from_bytes("move.toml", task_text).unwrap(), &chain).unwrap();
    let catalogue_text = format!(
        "[[motor]]\nname = \"test motor\"\nmaker = \"test\"\nkind = \"bldc\"\nrated_torque_nm = 1.0\npeak_torque_nm = 5.0\n\
         rated_speed_rpm = 100000\nmax_speed_rpm = 100000\nrotor_inertia_kg_m2 = {j_motor}\nmass_kg = 0.1\n\
         torque_constant_nm_a = {k_t}\nterminal_resistance_ohm = {r_ohm}\nsource = \"made up for this test\"\n"
    );
    let catalogue =
        modyn::input::catalogue::parse(&SourceFile::from_bytes("one.toml", catalogue_text).unwrap()).unwrap();
    let found = run(&chain, &task, &catalogue, true, 0.0);
    let drive = &found.ranking[0].motors.as_ref().unwrap()[0];
    let Some(modyn::sizing::transmission::Transmission::Gearbox { ratio, .. }) = drive.transmission else {
        panic!("a gearbox: {drive:?}")
    };
    let nearest =
        ratios.iter().copied().min_by(|a, b| (a / matched).ln().abs().total_cmp(&(b / matched).ln().abs())).unwrap();
    assert_eq!(ratio, nearest, "chosen {ratio}, matched {matched}");
    let torque_per_accel = j_motor * ratio + j_load / ratio;
    let copper = r_ohm / (k_t * k_t) * torque_per_accel * torque_per_accel * 120.0 / 7.0;
    let computed = drive.electrical.unwrap().copper_loss_j;
    // exact integrals of polynomials of degree ≤ 6 by Gauss–Lobatto (degree 9): rounding only
    assert!((computed - copper).abs() <= 1e-10 * copper, "copper loss {computed} J, closed form {copper} J");
}

/// The tool task on the shipped demining arm: every order the search calls feasible moves the
/// last module's frame exactly between the two poses the file's order reaches (forward
/// kinematics of each order's own joint task, independent of the inverse kinematics that made
/// it), and the file's order gets its own joint task back. A goal 10 m away: no order can do
/// it (out of reach, or reached only beyond a ball screw's length), and the search says so.
#[test]
fn a_tool_task_reaches_the_same_poses_in_every_feasible_order() {
    use modyn::design::cartesian::{joint_task_for, tool_move_of};
    use modyn::dynamics::chain::{Workspace, tool_pose};
    use modyn::model::ChainModel;
    let arm = modyn::input::builtin::trttr_demining();
    let task = modyn::input::builtin::task("tasks/trttr-demining.toml", &arm).unwrap();
    let tool = tool_move_of(&arm, &task);
    let catalogue = modyn::input::builtin::catalogue();
    let mut options =
        SearchOptions { top: 1, tool: Some(tool), ..SearchOptions::new(Objective::MechanicalWork, &catalogue) };
    let found = search(&arm, &task, &options).unwrap();
    let mut feasible = 0;
    for r in found.ranking.iter().filter(|r| r.infeasible_reason.is_none()) {
        let order: Vec<usize> =
            r.order.iter().map(|n| arm.modules.iter().position(|m| &m.name == n).unwrap()).collect();
        let reached = joint_task_for(&arm, &task, &order, &tool).unwrap();
        let reordered = arm.reordered(&order);
        let model = ChainModel::compile(&reordered);
        let mut ws = Workspace::new(&model);
        for (end, target) in [(false, tool.start), (true, tool.goal)] {
            let q: Vec<f64> = order
                .iter()
                .map(|&m| reached.task.motion_of(m).map(|x| if end { x.to } else { x.from }).unwrap())
                .collect();
            let pose = tool_pose(&model, &mut ws, &q);
            let miss = (pose.translation - target.position_m).norm();
            assert!(miss < 1e-9, "{:?}: the tool misses its pose by {miss} m", r.order);
        }
        feasible += 1;
    }
    // the orders that reach the goal do it within their screws' lengths: none is infeasible for a
    // screw (the goal is solved again within them where the first solution overruns one)
    assert!(
        found.ranking.iter().filter_map(|r| r.infeasible_reason.as_deref()).all(|why| why.contains("cannot reach")),
        "{:?}",
        found.ranking.iter().filter_map(|r| r.infeasible_reason.as_deref()).collect::<Vec<_>>()
    );
    assert!(feasible >= 13, "{feasible} feasible orders");
    // the file's order: its own task, to the inverse kinematics' tolerance
    let plain = search(&arm, &task, &SearchOptions { tool: None, ..options }).unwrap();
    let work = |s: &ArrangementSearch| {
        s.ranking.iter().find(|r| r.order.join(" ") == "v1 q1 v2 v3 q2").unwrap().mechanical_work_j
    };
    assert!((work(&found) - work(&plain)).abs() < 1e-6 * work(&plain), "{} against {}", work(&found), work(&plain));
    // out of reach everywhere
    options.tool = Some(modyn::motion::laws::ToolMove {
        goal: modyn::dynamics::chain::ToolTarget {
            position_m: nalgebra::Vector3::new(10.0, 10.0, 10.0),
            direction: None,
        },
        ..tool
    });
    let none = search(&arm, &task, &options).unwrap();
    assert!(none.ranking.iter().all(|r| r.infeasible_reason.is_some()));
    let why = none.shortfall().unwrap();
    // (the unlimited translations reach it, beyond their screws' lengths, or the rest cannot)
    assert!(why.contains("no order of the modules can do the task"), "{why}");
    assert!(none.ranking.iter().any(|r| r.infeasible_reason.as_deref().unwrap().contains("cannot reach")));
}

/// An unlimited rotation that the task turns past π: inverse kinematics gives angles in
/// (−π, π], but the same pose a whole turn on is the task's own goal, and the file's order gets
/// its task back (q1 to 4 rad, not to 4 − 2π: the long way round would cost another 2.28 rad of
/// motion and change every force along it).
#[test]
fn a_tool_task_does_not_turn_an_unlimited_rotation_the_long_way_round() {
    use modyn::design::cartesian::{joint_task_for, tool_move_of};
    let arm = modyn::input::builtin::trttr_demining();
    let mut task = modyn::input::builtin::task("tasks/trttr-demining.toml", &arm).unwrap();
    let q1 = arm.modules.iter().position(|m| m.name == "q1").unwrap();
    assert_eq!(arm.modules[q1].travel, None, "q1 turns without limits");
    let k = task.motions.iter().position(|m| m.index == q1).unwrap();
    task.motions[k].to = 4.0;
    let tool = tool_move_of(&arm, &task);
    let order: Vec<usize> = (0..arm.dof()).collect();
    let reached = joint_task_for(&arm, &task, &order, &tool).unwrap();
    for (got, want) in reached.task.motions.iter().zip(&task.motions) {
        assert!((got.from - want.from).abs() < 1e-9 && (got.to - want.to).abs() < 1e-9, "{got:?} against {want:?}");
    }
}
