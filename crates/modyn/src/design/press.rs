//! Designing seed 001's spring wall press for a range of pipes (`modyn design-press`): the spring
//! stiffness, its preload and the lead screw's travel, so that the robot holds where holding is
//! hardest and no wheel is overloaded where the press is strongest.
//!
//! # The linkage across diameters
//!
//! `[wall_press]` gives one leg's linkage (`sizing::traction`'s module docs draw it) at the pipe
//! diameter D₀ of `[press_design] pipe_diameter_mm`: arm angle α₀, rod angle β₀, compression x₀.
//! With the wheel radius r_w and the arm O–W of length L1 + L2, the pivot O sits at
//! r_O = D₀/2 − r_w − (L1 + L2) sin α₀ from the pipe axis, and the rod (A to the slider S) has
//! the length L_r = L1 sin α₀ / sin β₀ (A's height above the guide, seen from O and from S).
//! In a pipe of diameter D the wheel touches the wall when
//!
//! ```text
//!     sin α = (D/2 − r_w − r_O) / (L1 + L2),   sin β = L1 sin α / L_r,
//!     s = L1 cos α + L_r cos β          (the slider's distance from O along the axis)
//! ```
//!
//! A smaller pipe closes the arm (α falls), pushes the slider away from O (s grows) and
//! compresses the spring by as much: with the lead screw's seat fixed, x(D) = x(D′) + s(D) − s(D′).
//! The press force per leg is F(D) = c(α, β) k x(D) (c from [`WallPress::mechanism_constant`]).
//!
//! # The design (passive over the range, as section 2.3 describes the spring)
//!
//! - **Holding.** F_hold: the least press per leg that holds the robot at every inclination of
//!   the range with friction μ/(1 + m) — available friction at least (1 + m) times the required
//!   traction, m the slip margin ([`traction_row`]'s least press). The weakest press is in the
//!   largest pipe, so F(D_max) = F_hold sets the preload: x(D_max) = F_hold / (c(D_max) k).
//! - **Not overloading.** F_cap: the largest press per leg for which no wheel's normal force
//!   exceeds N_max / (1 + m) at any inclination of the range (the lower wheels carry the weight
//!   too below 90°; bisection on [`traction_row`]'s largest wheel normal force, which grows with
//!   the press). The strongest press is in the smallest pipe: F(D_min) = F_cap sets the
//!   stiffness, k = (F_cap − F_hold c_min / c_max) / (c_min (s(D_min) − s(D_max))) — the stiffest
//!   spring that spans the range, so the shortest spring and screw travel. The force need not be
//!   largest at D_min (c grows with D while x falls: in the shipped linkage it peaks near the
//!   middle of the range), so it is checked on a grid of 401 diameters and k lowered (bisection)
//!   until its peak is F_cap.
//! - **The lead screw** retracts the seat until the spring is free with the wheels at D_min (so
//!   that the robot slides into the smallest pipe of the range) and advances it to the preload:
//!   travel u = x(D_max) + s(D_min) − s(D_max) = x(D_min). At the seat it holds the spring's force,
//!   largest at D_min: F_screw = k x(D_min); the torque to turn it, F_screw · lead / (2π η),
//!   is checked against the press motor of `[press_design]` when the model gives it.
//!
//! The motors' torque is not part of the design (`modyn traction` checks it with the press).

use super::super::sizing::traction::{
    STANDARD_GRAVITY_M_S2, TractionConditions, TractionError, TractionRobot, WallPress, traction_row,
};
use crate::model::{PressDesignSetup, Vehicle};

/// What the press must do.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PressRequest {
    /// The smallest and the largest pipe diameter [m].
    pub pipe_diameter_m: [f64; 2],
    /// The least and the steepest inclination [deg], within 0 … 90.
    pub incline_deg: [f64; 2],
    /// The lowest wheel-wall friction coefficient μ [1].
    pub friction_coefficient: f64,
    /// m: hold with friction to spare by 1 + m, and keep wheels below N_max / (1 + m) [1].
    pub margin: f64,
}

/// The linkage in one pipe.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PressPoint {
    /// D [mm].
    pub pipe_diameter_mm: f64,
    /// α [deg].
    pub arm_angle_deg: f64,
    /// β [deg].
    pub rod_angle_deg: f64,
    /// c [1].
    pub mechanism_constant: f64,
    /// x [m].
    pub spring_compression_m: f64,
    /// F = c k x [N].
    pub press_force_per_leg_n: f64,
    /// The least available-friction / required-traction ratio over the inclinations, at the
    /// request's friction [1].
    pub least_slip_margin: f64,
    /// Where it is least [deg].
    pub least_slip_margin_incline_deg: f64,
    /// The largest wheel normal force over the inclinations [N].
    pub most_wheel_normal_n: f64,
    /// … as a share of `max_normal_force_per_wheel_n` [%].
    pub normal_force_utilisation_percent: f64,
}

/// The press motor against the lead screw's torque.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PressMotorCheck {
    /// The motor's torque [N·m].
    pub available_nm: f64,
    /// The lead screw's [N·m].
    pub required_nm: f64,
    /// required / available [%].
    pub utilisation_percent: f64,
    /// required ≤ available.
    pub passes: bool,
}

/// The designed press.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PressDesign {
    /// The model's name.
    pub model: String,
    /// What was asked.
    pub request: PressRequest,
    /// F_hold: the least press per leg that holds with the margin [N].
    pub hold_press_per_leg_n: f64,
    /// F_cap: the most press per leg the wheels take with the margin [N].
    pub cap_press_per_leg_n: f64,
    /// k [N/m].
    pub spring_stiffness_n_per_m: f64,
    /// x at D_max: the preload [m].
    pub preload_compression_m: f64,
    /// x at the model's design diameter (`[wall_press] spring_compression_m` for this design) [m].
    pub design_pipe_compression_m: f64,
    /// The model's design diameter [mm].
    pub design_pipe_diameter_mm: f64,
    /// u: the seat's travel from free at D_min to the preload [m].
    pub lead_screw_travel_m: f64,
    /// The largest force on the seat, k x(D_min) [N].
    pub lead_screw_force_n: f64,
    /// Its torque, F lead / (2π η) [N·m].
    pub lead_screw_torque_nm: f64,
    /// The model's press motor against it, if the model names one.
    pub press_motor: Option<PressMotorCheck>,
    /// The linkage across the diameters, smallest first.
    pub points: Vec<PressPoint>,
}

/// Why no press could be designed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PressDesignError {
    /// A table is missing.
    #[error(
        "designing the press needs the model's [wall_press], [traction] and [press_design] tables (docs/model-format.md)"
    )]
    MissingTables,
    /// A request figure is out of range.
    #[error("{0}")]
    Request(String),
    /// The linkage cannot reach a pipe.
    #[error(
        "the leg cannot reach a pipe of {diameter_mm} mm: sin α = {sin_alpha:.4} (the linkage of [wall_press] at \
         {design_mm} mm reaches {reach_mm}); narrow --pipe-diameter-mm"
    )]
    OutOfReach {
        /// D [mm].
        diameter_mm: f64,
        /// sin α it would need.
        sin_alpha: f64,
        /// D₀ [mm].
        design_mm: f64,
        /// The diameters it reaches, in words.
        reach_mm: String,
    },
    /// No press holds at some inclination.
    #[error(
        "no press holds the robot at {incline_deg}° with μ = {friction} and margin {margin}: the friction is too low"
    )]
    NoPressHolds {
        /// γ [deg].
        incline_deg: f64,
        /// μ.
        friction: f64,
        /// m.
        margin: f64,
    },
    /// Holding overloads the wheels.
    #[error(
        "holding takes {hold_n:.2} N per leg but the wheels take at most {cap_n:.2} N per leg with margin {margin}: \
         raise max_normal_force_per_wheel_n, the friction, or lower the margin"
    )]
    Overloaded {
        /// F_hold [N].
        hold_n: f64,
        /// F_cap [N].
        cap_n: f64,
        /// m.
        margin: f64,
    },
    /// The traction calculation refused.
    #[error(transparent)]
    Traction(#[from] TractionError),
}

/// The linkage of `[wall_press]` moved to other pipes (the module docs).
#[derive(Debug, Clone, Copy)]
struct Linkage {
    press: WallPress,
    wheel_radius_m: f64,
    pivot_radius_m: f64,
    rod_length_m: f64,
    design_diameter_m: f64,
}

/// The linkage in a pipe of diameter D.
#[derive(Debug, Clone, Copy)]
struct Pose {
    arm_angle_rad: f64,
    rod_angle_rad: f64,
    slider_m: f64,
}

impl Linkage {
    fn of(press: &WallPress, setup: &PressDesignSetup, wheel_radius_m: f64) -> Linkage {
        let arm = press.pivot_to_rod_joint_m + press.rod_joint_to_wheel_m;
        Linkage {
            press: *press,
            wheel_radius_m,
            pivot_radius_m: setup.pipe_diameter_m / 2.0 - wheel_radius_m - arm * press.arm_angle_rad.sin(),
            rod_length_m: press.pivot_to_rod_joint_m * press.arm_angle_rad.sin() / press.rod_angle_rad.sin(),
            design_diameter_m: setup.pipe_diameter_m,
        }
    }

    fn sin_alpha(&self, diameter_m: f64) -> f64 {
        let arm = self.press.pivot_to_rod_joint_m + self.press.rod_joint_to_wheel_m;
        (diameter_m / 2.0 - self.wheel_radius_m - self.pivot_radius_m) / arm
    }

    fn at(&self, diameter_m: f64) -> Result<Pose, PressDesignError> {
        let l1 = self.press.pivot_to_rod_joint_m;
        let sin_alpha = self.sin_alpha(diameter_m);
        let sin_beta = l1 * sin_alpha / self.rod_length_m;
        if !(sin_alpha > 0.0 && sin_alpha < 1.0 && sin_beta < 1.0) {
            let arm = self.press.pivot_to_rod_joint_m + self.press.rod_joint_to_wheel_m;
            // α in (0, π/2) and β < π/2: sin α < min(1, L_r / L1)
            let top = arm * (self.rod_length_m / l1).min(1.0);
            let diameter = |s: f64| 2e3 * (self.pivot_radius_m + self.wheel_radius_m + s);
            return Err(PressDesignError::OutOfReach {
                diameter_mm: diameter_m * 1e3,
                sin_alpha,
                design_mm: self.design_diameter_m * 1e3,
                reach_mm: format!("{:.1} … {:.1} mm", diameter(0.0), diameter(top)),
            });
        }
        let (alpha, beta) = (sin_alpha.asin(), sin_beta.asin());
        Ok(Pose {
            arm_angle_rad: alpha,
            rod_angle_rad: beta,
            slider_m: l1 * alpha.cos() + self.rod_length_m * beta.cos(),
        })
    }

    /// The press with its angles in `pose`, stiffness `k` and compression `x`.
    fn press_at(&self, pose: &Pose, k: f64, x: f64) -> WallPress {
        WallPress {
            arm_angle_rad: pose.arm_angle_rad,
            rod_angle_rad: pose.rod_angle_rad,
            spring_stiffness_n_per_m: k,
            spring_compression_m: x,
            ..self.press
        }
    }
}

/// Diameters of the table, smallest first, the ends included.
const POINTS: usize = 9;

/// Intervals of the grid on which the stiffness is checked against F_cap.
const CHECKS: usize = 400;

/// Inclinations checked: the range's ends and every 5° between.
fn inclines(range: [f64; 2]) -> Vec<f64> {
    let mut g = vec![range[0]];
    let mut next = (range[0] / 5.0).floor() * 5.0 + 5.0;
    while next < range[1] {
        g.push(next);
        next += 5.0;
    }
    if range[1] > range[0] {
        g.push(range[1]);
    }
    g
}

/// Designs `vehicle`'s wall press for `request` (module docs).
///
/// ```
/// use modyn::design::press::{PressRequest, design_press};
/// let robot = modyn::input::builtin::articulated_inspection();
/// let request = PressRequest { pipe_diameter_m: [0.39, 0.41], incline_deg: [0.0, 90.0], friction_coefficient: 0.5, margin: 0.3 };
/// let design = design_press(&robot, &request).unwrap();
/// let largest = design.points.last().unwrap();
/// assert!((largest.least_slip_margin - 1.3).abs() < 1e-9); // holds with the margin where it is hardest
/// ```
pub fn design_press(vehicle: &Vehicle, request: &PressRequest) -> Result<PressDesign, PressDesignError> {
    let (Some(press), Some(traction), Some(setup)) = (vehicle.wall_press, vehicle.traction, vehicle.press_design)
    else {
        return Err(PressDesignError::MissingTables);
    };
    let [d_min, d_max] = request.pipe_diameter_m;
    let [g_min, g_max] = request.incline_deg;
    let bad = |what: String| Err(PressDesignError::Request(what));
    if !(d_min > 0.0 && d_min < d_max && d_max.is_finite()) {
        return bad(format!(
            "--pipe-diameter-mm {}:{}: expected 0 < MIN < MAX (a spring spans a range of pipes)",
            d_min * 1e3,
            d_max * 1e3
        ));
    }
    if !(0.0 <= g_min && g_min <= g_max && g_max <= 90.0) {
        return bad(format!("--incline-deg {g_min}:{g_max}: expected 0 <= MIN <= MAX <= 90"));
    }
    if !(request.friction_coefficient > 0.0 && request.friction_coefficient.is_finite()) {
        return bad(format!("--friction {}: expected a friction coefficient > 0", request.friction_coefficient));
    }
    if !(request.margin >= 0.0 && request.margin.is_finite()) {
        return bad(format!("--margin {}: expected a margin >= 0 (0.3 = 30 % to spare)", request.margin));
    }
    press.validate()?;
    let robot = TractionRobot::from_vehicle(vehicle);
    let linkage = Linkage::of(&press, &setup, robot.wheel_radius_m);
    let conditions = |mu: f64| TractionConditions {
        friction_coefficient: mu,
        gravity_m_s2: STANDARD_GRAVITY_M_S2,
        acceleration_m_s2: 0.0,
        ..traction.conditions()
    };
    let grid = inclines(request.incline_deg);
    let spare = 1.0 + request.margin;
    // F_hold: the least press that holds everywhere with μ / (1 + m)
    let mut hold = 0.0_f64;
    for &g in &grid {
        let row = traction_row(&robot, &conditions(request.friction_coefficient / spare), &press, f64::INFINITY, g)?;
        let need = row.min_press_force_per_leg_n.ok_or(PressDesignError::NoPressHolds {
            incline_deg: g,
            friction: request.friction_coefficient,
            margin: request.margin,
        })?;
        hold = hold.max(need);
    }
    // F_cap: the most press with every wheel below N_max / (1 + m) at every inclination
    let limit = setup.max_normal_force_per_wheel_n / spare;
    let most_normal = |force: f64| -> Result<f64, TractionError> {
        let p = WallPress { spring_compression_m: press.compression_for_press_m(force), ..press };
        let mut most = 0.0_f64;
        for &g in &grid {
            most = most.max(
                traction_row(&robot, &conditions(request.friction_coefficient), &p, f64::INFINITY, g)?
                    .most_wheel_normal_n,
            );
        }
        Ok(most)
    };
    let wheels_per_leg = f64::from(robot.wheels_per_leg());
    let (mut lo, mut hi) = (0.0, limit * wheels_per_leg);
    if most_normal(lo)? > limit {
        return Err(PressDesignError::Overloaded { hold_n: hold, cap_n: 0.0, margin: request.margin });
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if most_normal(mid)? <= limit { lo = mid } else { hi = mid }
    }
    let cap = lo;
    if hold >= cap {
        return Err(PressDesignError::Overloaded { hold_n: hold, cap_n: cap, margin: request.margin });
    }
    // the spring: F(D_max) = F_hold, F(D_min) = F_cap, checked between
    let diameters: Vec<f64> = (0..POINTS).map(|i| d_min + (d_max - d_min) * i as f64 / (POINTS - 1) as f64).collect();
    let poses: Vec<Pose> = diameters.iter().map(|&d| linkage.at(d)).collect::<Result<_, _>>()?;
    let c = |p: &Pose| linkage.press_at(p, 1.0, 1.0).mechanism_constant();
    let (smallest, largest) = (&poses[0], &poses[POINTS - 1]);
    let travel = smallest.slider_m - largest.slider_m;
    let force_at = |p: &Pose, k: f64| c(p) * k * (hold / (c(largest) * k) + p.slider_m - largest.slider_m);
    let mut k = (cap - hold * c(smallest) / c(largest)) / (c(smallest) * travel);
    if !(k.is_finite() && k > 0.0) {
        return Err(PressDesignError::Overloaded { hold_n: hold, cap_n: cap, margin: request.margin });
    }
    // the press can peak inside the range (c grows with D as x falls): k is checked on a fine grid
    let fine: Vec<Pose> = (0..=CHECKS)
        .map(|i| linkage.at(d_min + (d_max - d_min) * i as f64 / CHECKS as f64))
        .collect::<Result<_, _>>()?;
    let peak = |k: f64| fine.iter().map(|p| force_at(p, k)).fold(0.0, f64::max);
    if peak(k) > cap * (1.0 + 1e-12) {
        let (mut lo, mut hi) = (0.0, k);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if peak(mid) <= cap { lo = mid } else { hi = mid }
        }
        k = lo;
    }
    let preload = hold / (c(largest) * k);
    let compression = |p: &Pose| preload + p.slider_m - largest.slider_m;
    let mut points = Vec::with_capacity(POINTS);
    for (d, p) in diameters.iter().zip(&poses) {
        let at = linkage.press_at(p, k, compression(p));
        let (mut least, mut least_at, mut most) = (f64::INFINITY, g_min, 0.0_f64);
        for &g in &grid {
            let row = traction_row(&robot, &conditions(request.friction_coefficient), &at, f64::INFINITY, g)?;
            if row.slip_margin < least {
                (least, least_at) = (row.slip_margin, g);
            }
            most = most.max(row.most_wheel_normal_n);
        }
        points.push(PressPoint {
            pipe_diameter_mm: d * 1e3,
            arm_angle_deg: p.arm_angle_rad.to_degrees(),
            rod_angle_deg: p.rod_angle_rad.to_degrees(),
            mechanism_constant: at.mechanism_constant(),
            spring_compression_m: compression(p),
            press_force_per_leg_n: at.press_force_n(),
            least_slip_margin: least,
            least_slip_margin_incline_deg: least_at,
            most_wheel_normal_n: most,
            normal_force_utilisation_percent: 100.0 * most / setup.max_normal_force_per_wheel_n,
        });
    }
    let design_pose = linkage.at(setup.pipe_diameter_m)?;
    let screw_force = k * compression(smallest);
    let screw_torque = screw_force * setup.lead_screw_lead_m / (std::f64::consts::TAU * setup.lead_screw_efficiency);
    Ok(PressDesign {
        model: vehicle.name.clone(),
        request: *request,
        hold_press_per_leg_n: hold,
        cap_press_per_leg_n: cap,
        spring_stiffness_n_per_m: k,
        preload_compression_m: preload,
        design_pipe_compression_m: compression(&design_pose),
        design_pipe_diameter_mm: setup.pipe_diameter_m * 1e3,
        lead_screw_travel_m: compression(smallest),
        lead_screw_force_n: screw_force,
        lead_screw_torque_nm: screw_torque,
        press_motor: setup.press_motor_torque_nm.map(|t| PressMotorCheck {
            available_nm: t,
            required_nm: screw_torque,
            utilisation_percent: 100.0 * screw_torque / t,
            passes: screw_torque <= t,
        }),
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request() -> PressRequest {
        PressRequest { pipe_diameter_m: [0.39, 0.41], incline_deg: [0.0, 90.0], friction_coefficient: 0.5, margin: 0.3 }
    }

    /// The linkage at its own design diameter is the file's (the same angles), and its
    /// kinematics agree with the mechanism constant by virtual work: with a frictionless slider,
    /// F_n dy = k x (−ds) for the wheel's radial position y = D/2, so c = −ds/dy (a central
    /// difference, h = 1 µm: error O(h²) ≈ 1e-12, tolerance 1e-7 for the rounding of s).
    #[test]
    fn the_linkage_reproduces_the_file_and_its_virtual_work() {
        let robot = crate::input::builtin::articulated_inspection();
        let (press, setup) = (robot.wall_press.unwrap(), robot.press_design.unwrap());
        let linkage = Linkage::of(&press, &setup, robot.wheels.radius_m);
        let pose = linkage.at(setup.pipe_diameter_m).unwrap();
        assert!((pose.arm_angle_rad - press.arm_angle_rad).abs() < 1e-12);
        assert!((pose.rod_angle_rad - press.rod_angle_rad).abs() < 1e-12);
        // virtual work without slider friction: F_n dy = k x (−ds), y = D/2 the wheel's radial
        // position, so c = −ds/dy = −2 ds/dD
        let frictionless = Linkage { press: WallPress { slider_friction_coefficient: 0.0, ..press }, ..linkage };
        let h = 1e-6;
        let s = |d: f64| frictionless.at(d).unwrap().slider_m;
        let ds_dy = (s(0.4 + h) - s(0.4 - h)) / h; // dy = dD / 2 = h per 2h of D
        let c = frictionless.press_at(&frictionless.at(0.4).unwrap(), 1.0, 1.0).mechanism_constant();
        assert!((c + ds_dy).abs() < 1e-7 * c, "c = {c}, −ds/dy = {}", -ds_dy);
    }

    /// The design meets its two limits exactly: in the largest pipe the least slip margin is
    /// 1 + m (available friction (1 + m) times the required traction at μ); where the press peaks
    /// (inside the range, for this linkage) the largest wheel force is N_max / (1 + m), to the
    /// 1/400 grid of the check; no diameter of the table breaks either; the lead screw's figures
    /// follow from k and the travel.
    #[test]
    fn the_design_holds_in_the_largest_pipe_and_spares_the_wheels_in_the_smallest() {
        let robot = crate::input::builtin::articulated_inspection();
        let d = design_press(&robot, &request()).unwrap();
        let (smallest, largest) = (d.points[0], d.points[POINTS - 1]);
        assert!((largest.least_slip_margin - 1.3).abs() < 1e-9, "{}", largest.least_slip_margin);
        assert_eq!(largest.least_slip_margin_incline_deg, 90.0);
        let n_max = robot.press_design.unwrap().max_normal_force_per_wheel_n;
        let most = d.points.iter().map(|p| p.most_wheel_normal_n).fold(0.0, f64::max);
        assert!((most - n_max / 1.3).abs() < 1e-3 * n_max, "{most}");
        assert!(
            d.points.iter().all(|p| p.least_slip_margin >= 1.3 - 1e-9 && p.most_wheel_normal_n <= n_max / 1.3 + 1e-9)
        );
        assert!(smallest.press_force_per_leg_n > largest.press_force_per_leg_n);
        assert!((d.lead_screw_force_n - d.spring_stiffness_n_per_m * d.lead_screw_travel_m).abs() < 1e-9);
        let setup = robot.press_design.unwrap();
        let torque =
            d.lead_screw_force_n * setup.lead_screw_lead_m / (std::f64::consts::TAU * setup.lead_screw_efficiency);
        assert!((d.lead_screw_torque_nm - torque).abs() < 1e-12);
    }

    #[test]
    fn impossible_requests_say_why() {
        let robot = crate::input::builtin::articulated_inspection();
        let err = |r: PressRequest| design_press(&robot, &r).unwrap_err().to_string();
        assert!(err(PressRequest { pipe_diameter_m: [0.41, 0.39], ..request() }).contains("0 < MIN < MAX"));
        assert!(
            err(PressRequest { pipe_diameter_m: [0.2, 0.41], ..request() }).contains("cannot reach a pipe of 200 mm")
        );
        assert!(err(PressRequest { friction_coefficient: 0.05, ..request() }).contains("no press holds"));
        assert!(err(PressRequest { margin: 5.0, ..request() }).contains("wheels take at most"));
        let no_tables = Vehicle { press_design: None, ..robot.clone() };
        assert!(design_press(&no_tables, &request()).unwrap_err().to_string().contains("[press_design]"));
    }
}
