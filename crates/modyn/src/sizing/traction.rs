//! Wheel traction and the spring wall press of seed 001's in-pipe robot in an inclined pipe
//! (section 3.3, eqs 28-32).
//!
//! # Mechanism (section 3.3, F_n = c·k·x)
//!
//! Figure 3.2 is not in the paper's text, so modyn reconstructs the linkage from the symbols the
//! formula for c uses (L1, L2, α, β, μ) and from section 2.1 ("a pantograph mechanism housing a
//! spring, along with a lead screw"). Each leg hangs on an arm pivoted on the module at O. The
//! arm leaves O at the angle α from the pipe axis; a rod joins the arm at A, L1 from O, to a
//! slider S on a guide through O parallel to the axis; the rod makes the angle β with the axis
//! (triangle O-A-S: angle α at O, β at S). The wheel axle sits at W, L1 + L2 from O along the
//! arm. The spring, compressed by x, pushes S toward O with k·x and opens the arm; the guide's
//! friction μ_s opposes the slider. Virtual work (see [`WallPress::mechanism_constant`]) gives
//!
//! ```text
//!     F_n = c·k·x,   c = L1 sin(α + β) / ((L1 + L2) cos α (cos β + μ_s sin β))
//! ```
//!
//! for the force normal to the pipe wall. The paper's c lacks the 1/cos α: it is the wheel force
//! perpendicular to the arm ([`WallPress::paper_mechanism_constant`], `docs/drafts/traction-errata.md`).
//!
//! # Statics in a pipe inclined at γ (eqs 28-32)
//!
//! Assumptions, each a choice where the paper is silent:
//!
//! - Each module has two legs in the vertical plane through the pipe axis, an upper and a
//!   lower one, each with half of the module's wheels (`count_per_module = 4`: two per leg).
//! - Each module carries its own weight; the articulation joint passes no normal load.
//! - Normal forces of module i with weight component W_i = m_i g cos γ across the axis: the
//!   whole-body balance across the axis (eq 32) gives N_low − N_up = W_i, and the press
//!   mechanism, whose sprung legs hold the module between them, gives N_up + N_low = 2 F_n with
//!   F_n = c·k·x the press force per leg. So N_up = F_n − W_i/2, N_low = F_n + W_i/2 while
//!   F_n ≥ W_i/2; below that the upper wheels lift off and the module rolls on its lower wheels
//!   like a ground vehicle: N_up = 0, N_low = W_i. In a horizontal pipe no press is needed when
//!   the lower wheels' grip μ m_d g beats the rolling resistance; in a vertical one (W_i = 0)
//!   the press is the only normal force, as the paper says after eq 32.
//! - Rolling resistance (eq 28) acts on every wheel: F_rr = C_rr Σ N.
//! - Required traction (eq 30, plus the inertial term): F_req = m g sin γ + F_rr + m a.
//! - Each driven wheel delivers at most μ N (eqs 29, 31) and at most τ_max / r (its motor). The
//!   driven wheels share F_req as well as they can: the torque per driven wheel is r·T*, with T*
//!   the least per-wheel cap such that Σ min(T*, μ N_i) = F_req ("water filling"). When no
//!   driven wheel is at its friction limit this is the equal share r F_req / n_driven.
//! - As eq 31 does, the whole wheel torque counts against friction (the rolling-resistance
//!   moment of a driven wheel is not subtracted): conservative by C_rr N per driven wheel.
//! - The wheels' spin inertia (I_w a / r per wheel) and the change of c with the module's sag
//!   under its weight are neglected.
//!
//! Inputs are SI; the inclination is in radians except where a name says `_deg`.

use std::f64::consts::FRAC_PI_2;

use crate::model::Vehicle;
pub use crate::model::wall_press::{DrivenWheels, TractionSetup, WallPress};

/// Standard acceleration of gravity g_n [m/s²] (CGPM 1901; ISO 80000-3).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// Invalid input to the traction and wall-press calculations.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum TractionError {
    /// A number outside its physical range.
    #[error("`{field}` = {} is out of range: expected {expected}", crate::math::units::shortest(*value))]
    OutOfRange {
        /// Field name as it appears in the struct (and, with the same name, in files).
        field: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range, in words.
        expected: &'static str,
    },
    /// The wheels cannot be split evenly between a module's two legs.
    #[error("`wheels_per_module` = {value}: expected an even number >= 2 (half on each of a module's two legs)")]
    WheelCount {
        /// The offending count.
        value: u32,
    },
}

fn check(field: &'static str, value: f64, ok: bool, expected: &'static str) -> Result<(), TractionError> {
    if ok { Ok(()) } else { Err(TractionError::OutOfRange { field, value, expected }) }
}

/// (sin γ, cos γ), exact at γ = 0 and γ = π/2 so that the limiting cases have no round-off
/// (cos(π/2) would be 6.1e-17).
fn incline_sin_cos(incline_rad: f64) -> (f64, f64) {
    if incline_rad == 0.0 {
        (0.0, 1.0)
    } else if incline_rad == FRAC_PI_2 {
        (1.0, 0.0)
    } else {
        incline_rad.sin_cos()
    }
}

/// Degrees to radians, exact at 90°.
fn incline_deg_to_rad(incline_deg: f64) -> f64 {
    if incline_deg == 90.0 { FRAC_PI_2 } else { incline_deg.to_radians() }
}

// ---------------------------------------------------------------------------------------------
// Wall press (section 3.3)
// ---------------------------------------------------------------------------------------------

impl WallPress {
    /// Checks every field against its physical range; the error names the first offender.
    pub fn validate(&self) -> Result<(), TractionError> {
        let open_quarter = |v: f64| v > 0.0 && v < FRAC_PI_2;
        check(
            "spring_stiffness_n_per_m",
            self.spring_stiffness_n_per_m,
            self.spring_stiffness_n_per_m > 0.0 && self.spring_stiffness_n_per_m.is_finite(),
            "a finite stiffness > 0 N/m",
        )?;
        check(
            "spring_compression_m",
            self.spring_compression_m,
            self.spring_compression_m >= 0.0 && self.spring_compression_m.is_finite(),
            "a finite compression >= 0 m",
        )?;
        check(
            "pivot_to_rod_joint_m",
            self.pivot_to_rod_joint_m,
            self.pivot_to_rod_joint_m > 0.0 && self.pivot_to_rod_joint_m.is_finite(),
            "a finite length > 0 m",
        )?;
        check(
            "rod_joint_to_wheel_m",
            self.rod_joint_to_wheel_m,
            self.rod_joint_to_wheel_m >= 0.0 && self.rod_joint_to_wheel_m.is_finite(),
            "a finite length >= 0 m",
        )?;
        check(
            "arm_angle_rad",
            self.arm_angle_rad,
            open_quarter(self.arm_angle_rad),
            "0 < α < π/2 rad (the arm between the pipe axis and the radial direction)",
        )?;
        check(
            "rod_angle_rad",
            self.rod_angle_rad,
            open_quarter(self.rod_angle_rad),
            "0 < β < π/2 rad (the rod between the pipe axis and the radial direction)",
        )?;
        check(
            "slider_friction_coefficient",
            self.slider_friction_coefficient,
            self.slider_friction_coefficient >= 0.0 && self.slider_friction_coefficient.is_finite(),
            "a finite coefficient >= 0",
        )
    }

    /// Length of the rod A-S [m]: the law of sines in triangle O-A-S, ℓ = L1 sin α / sin β.
    pub fn rod_length_m(&self) -> f64 {
        self.pivot_to_rod_joint_m * self.arm_angle_rad.sin() / self.rod_angle_rad.sin()
    }

    /// The mechanism constant c of F_n = c·k·x [1], F_n normal to the pipe wall:
    /// c = L1 sin(α + β) / ((L1 + L2) cos α (cos β + μ_s sin β)).
    ///
    /// Derivation. Slider S on the axis at s = L1 cos α + ℓ cos β, with L1 sin α = ℓ sin β
    /// (rod closure); wheel axle at radius y = (L1 + L2) sin α. Differentiating the closure,
    /// dβ/dα = L1 cos α / (ℓ cos β), so ds/dα = −L1 sin(α + β) / cos β and
    /// dy/dα = (L1 + L2) cos α. Slider statics along the guide: k x = F_rod (cos β + μ_s sin β)
    /// (the rod presses the slider on its guide with F_rod sin β, friction μ_s times that opposes
    /// the spring). Virtual work on the arm with the net axial push F_rod cos β:
    /// F_rod cos β (−ds) = F_n dy, hence the formula. Friction is taken opposing the spring (arm
    /// opening against the wall), the lower end of the press's hysteresis band, which is the
    /// conservative end for traction. Checked against a finite difference of the kinematics and
    /// against the arm's moment balance in the tests.
    pub fn mechanism_constant(&self) -> f64 {
        let (alpha, beta) = (self.arm_angle_rad, self.rod_angle_rad);
        let (l1, l2, mu) = (self.pivot_to_rod_joint_m, self.rod_joint_to_wheel_m, self.slider_friction_coefficient);
        l1 * (alpha + beta).sin() / ((l1 + l2) * alpha.cos() * (beta.cos() + mu * beta.sin()))
    }

    /// The paper's c (section 3.3), as printed:
    /// c = L1/(L1 + L2) · sin(α + β)/(μ sin β + cos β) [1]. It equals
    /// [`Self::mechanism_constant`] × cos α: the wheel force perpendicular to the arm rather than
    /// normal to the wall (`docs/drafts/traction-errata.md`).
    pub fn paper_mechanism_constant(&self) -> f64 {
        let (alpha, beta) = (self.arm_angle_rad, self.rod_angle_rad);
        let (l1, l2, mu) = (self.pivot_to_rod_joint_m, self.rod_joint_to_wheel_m, self.slider_friction_coefficient);
        l1 / (l1 + l2) * (alpha + beta).sin() / (mu * beta.sin() + beta.cos())
    }

    /// F_n = c·k·x: the force one leg presses on the wall [N].
    pub fn press_force_n(&self) -> f64 {
        self.mechanism_constant() * self.spring_stiffness_n_per_m * self.spring_compression_m
    }

    /// The spring compression x = F_n / (c k) that gives the press force `press_force_n` [m].
    pub fn compression_for_press_m(&self, press_force_n: f64) -> f64 {
        press_force_n / (self.mechanism_constant() * self.spring_stiffness_n_per_m)
    }
}

// ---------------------------------------------------------------------------------------------
// Robot and conditions
// ---------------------------------------------------------------------------------------------

/// The figures of the two-module robot that traction needs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TractionRobot {
    /// Mass of the base (front) module with its wheels [kg].
    pub base_mass_kg: f64,
    /// Mass of the trailer (rear) module with its wheels [kg].
    pub trailer_mass_kg: f64,
    /// Wheel rolling radius r [m].
    pub wheel_radius_m: f64,
    /// Wheels on each module, half on its upper leg and half on its lower leg.
    pub wheels_per_module: u32,
}

impl TractionRobot {
    /// The traction figures of a [`Vehicle`]: its module masses (which include the wheels),
    /// wheel radius and wheel count.
    pub fn from_vehicle(vehicle: &Vehicle) -> TractionRobot {
        TractionRobot {
            base_mass_kg: vehicle.base.mass_kg,
            trailer_mass_kg: vehicle.trailer.mass_kg,
            wheel_radius_m: vehicle.wheels.radius_m,
            wheels_per_module: vehicle.wheels.count_per_module,
        }
    }

    /// Checks every field; the error names the first offender.
    pub fn validate(&self) -> Result<(), TractionError> {
        let positive = |v: f64| v > 0.0 && v.is_finite();
        check("base_mass_kg", self.base_mass_kg, positive(self.base_mass_kg), "a finite mass > 0 kg")?;
        check("trailer_mass_kg", self.trailer_mass_kg, positive(self.trailer_mass_kg), "a finite mass > 0 kg")?;
        check("wheel_radius_m", self.wheel_radius_m, positive(self.wheel_radius_m), "a finite radius > 0 m")?;
        if self.wheels_per_module < 2 || !self.wheels_per_module.is_multiple_of(2) {
            return Err(TractionError::WheelCount { value: self.wheels_per_module });
        }
        Ok(())
    }

    /// Total mass m = m_b + m_t [kg].
    pub fn mass_kg(&self) -> f64 {
        self.base_mass_kg + self.trailer_mass_kg
    }

    /// Wheels on each leg, half a module's [1].
    pub fn wheels_per_leg(&self) -> u32 {
        self.wheels_per_module / 2
    }
}

impl DrivenWheels {
    /// Whether the base and the trailer module are driven.
    fn modules(self) -> [bool; 2] {
        match self {
            DrivenWheels::All => [true, true],
            DrivenWheels::Base => [true, false],
            DrivenWheels::Trailer => [false, true],
        }
    }
}

/// Contact and motion conditions in the pipe (everything but the inclination).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TractionConditions {
    /// μ: static friction coefficient between wheel and pipe wall (eqs 29, 31) [1].
    pub friction_coefficient: f64,
    /// C_rr: rolling-resistance coefficient (eq 28) [1].
    pub rolling_resistance_coefficient: f64,
    /// a: acceleration along the pipe axis, uphill positive [m/s²].
    pub acceleration_m_s2: f64,
    /// g: gravitational acceleration [m/s²].
    pub gravity_m_s2: f64,
    /// Which wheels drive.
    pub driven: DrivenWheels,
}

impl TractionConditions {
    /// Checks every field; the error names the first offender.
    pub fn validate(&self) -> Result<(), TractionError> {
        check(
            "friction_coefficient",
            self.friction_coefficient,
            self.friction_coefficient >= 0.0 && self.friction_coefficient.is_finite(),
            "a finite coefficient >= 0",
        )?;
        check(
            "rolling_resistance_coefficient",
            self.rolling_resistance_coefficient,
            (0.0..1.0).contains(&self.rolling_resistance_coefficient),
            "0 <= C_rr < 1 (a ratio, not a percentage)",
        )?;
        check(
            "acceleration_m_s2",
            self.acceleration_m_s2,
            self.acceleration_m_s2 >= 0.0 && self.acceleration_m_s2.is_finite(),
            "a finite uphill acceleration >= 0 m/s² (deceleration needs less traction: use 0)",
        )?;
        check(
            "gravity_m_s2",
            self.gravity_m_s2,
            self.gravity_m_s2 > 0.0 && self.gravity_m_s2.is_finite(),
            "a finite magnitude > 0 m/s²",
        )
    }
}

impl TractionSetup {
    /// These settings as [`TractionConditions`], under standard gravity g_n.
    pub fn conditions(&self) -> TractionConditions {
        TractionConditions {
            friction_coefficient: self.friction_coefficient,
            rolling_resistance_coefficient: self.rolling_resistance_coefficient,
            acceleration_m_s2: self.acceleration_m_s2,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
            driven: self.driven,
        }
    }
}

fn check_incline(incline_rad: f64) -> Result<(), TractionError> {
    check(
        "incline_rad",
        incline_rad,
        (0.0..=FRAC_PI_2).contains(&incline_rad),
        "0 <= γ <= π/2 rad (horizontal to vertical, climbing)",
    )
}

fn check_press(press_force_n: f64) -> Result<(), TractionError> {
    check("press_force_n", press_force_n, press_force_n >= 0.0 && press_force_n.is_finite(), "a finite force >= 0 N")
}

fn check_torque(max_wheel_torque_nm: f64) -> Result<(), TractionError> {
    check(
        "max_wheel_torque_nm",
        max_wheel_torque_nm,
        max_wheel_torque_nm >= 0.0 && !max_wheel_torque_nm.is_nan(),
        ">= 0 N·m (infinity: torque never limits)",
    )
}

// ---------------------------------------------------------------------------------------------
// Normal forces and traction at one inclination
// ---------------------------------------------------------------------------------------------

/// Normal forces on one module's wheels.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ModuleContact {
    /// Whether the motors drive this module's wheels.
    pub driven: bool,
    /// Normal force on each upper-leg wheel [N]; 0 when lifted off.
    pub upper_wheel_normal_n: f64,
    /// Normal force on each lower-leg wheel [N].
    pub lower_wheel_normal_n: f64,
    /// The press is below half the module's weight across the axis, so the upper wheels do not
    /// touch the wall.
    pub upper_wheels_lifted: bool,
}

/// Normal-force balance of one module (eq 32 with the mechanism closure, module docs):
/// weight across the axis W = m g cos γ, press F_n per leg.
fn module_contact(mass_kg: f64, driven: bool, cos_incline: f64, g: f64, press_force_n: f64, w: f64) -> ModuleContact {
    let weight_n = mass_kg * g * cos_incline;
    // N_up + N_low = 2 F_n, N_low − N_up = W while the upper wheels touch (2 F_n ≥ W)
    let (upper, lower, lifted) = if 2.0 * press_force_n >= weight_n {
        (press_force_n - 0.5 * weight_n, press_force_n + 0.5 * weight_n, false)
    } else {
        (0.0, weight_n, true)
    };
    ModuleContact {
        driven,
        upper_wheel_normal_n: upper / w,
        lower_wheel_normal_n: lower / w,
        upper_wheels_lifted: lifted,
    }
}

/// Both modules' contacts.
fn contacts(
    robot: &TractionRobot,
    cond: &TractionConditions,
    cos_incline: f64,
    press_force_n: f64,
) -> [ModuleContact; 2] {
    let w = f64::from(robot.wheels_per_leg());
    let [db, dt] = cond.driven.modules();
    [
        module_contact(robot.base_mass_kg, db, cos_incline, cond.gravity_m_s2, press_force_n, w),
        module_contact(robot.trailer_mass_kg, dt, cos_incline, cond.gravity_m_s2, press_force_n, w),
    ]
}

/// Both modules' wheel normal forces at press force `press_force_n` per leg and inclination
/// `incline_rad` (the split of the module docs), without validating the inputs: for a simulator
/// that has validated them once and asks at every evaluation (`sim::climb`).
pub fn module_contacts(
    robot: &TractionRobot,
    cond: &TractionConditions,
    incline_rad: f64,
    press_force_n: f64,
) -> [ModuleContact; 2] {
    contacts(robot, cond, incline_sin_cos(incline_rad).1, press_force_n)
}

/// Driven wheel groups as (count, normal force per wheel [N]): each driven module's upper and
/// lower wheels.
fn driven_groups(modules: &[ModuleContact; 2], w: f64) -> [(f64, f64); 4] {
    let mut groups = [(0.0, 0.0); 4];
    for (k, m) in modules.iter().enumerate() {
        if m.driven {
            groups[2 * k] = (w, m.upper_wheel_normal_n);
            groups[2 * k + 1] = (w, m.lower_wheel_normal_n);
        }
    }
    groups
}

/// The least per-wheel traction T* with Σ count·min(T*, limit) = demand, limits = μ N per
/// wheel (eq 31): the traction each driven wheel must be able to deliver. None when the demand
/// exceeds the total friction Σ count·limit (the wheels slip).
fn water_level(mut groups: [(f64, f64); 4], demand_n: f64) -> Option<f64> {
    if demand_n <= 0.0 {
        return Some(0.0);
    }
    groups.sort_by(|a, b| a.1.total_cmp(&b.1));
    // on T ∈ [limit_{k−1}, limit_k]: F(T) = Σ_{j<k} c_j limit_j + (Σ_{j≥k} c_j) T
    let mut saturated_n = 0.0;
    let mut remaining: f64 = groups.iter().map(|g| g.0).sum();
    for (count, limit) in groups {
        if count == 0.0 {
            continue;
        }
        if demand_n <= saturated_n + remaining * limit {
            return Some((demand_n - saturated_n) / remaining);
        }
        saturated_n += count * limit;
        remaining -= count;
    }
    None
}

/// Normal forces, rolling resistance and traction at one inclination and press force.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TractionState {
    /// γ [rad].
    pub incline_rad: f64,
    /// F_n: press force per leg [N].
    pub press_force_per_leg_n: f64,
    /// Base module's contact.
    pub base: ModuleContact,
    /// Trailer module's contact.
    pub trailer: ModuleContact,
    /// Σ N over all wheels [N].
    pub normal_force_sum_n: f64,
    /// F_rr = C_rr Σ N (eq 28) [N].
    pub rolling_resistance_n: f64,
    /// m g sin γ [N].
    pub gravity_along_axis_n: f64,
    /// m a [N].
    pub inertial_force_n: f64,
    /// F_req = m g sin γ + F_rr + m a (eq 30) [N].
    pub required_traction_n: f64,
    /// μ Σ N over the driven wheels (eq 29) [N].
    pub available_friction_n: f64,
    /// available friction / required traction [1]; slip-free needs ≥ 1. `f64::INFINITY` when no
    /// traction is required (serialises to JSON as null).
    pub slip_margin: f64,
    /// Least torque each driven wheel must deliver without any wheel slipping (eq 31 per
    /// wheel, water-filled; module docs) [N·m]. None when the wheels slip (slip margin < 1).
    pub wheel_torque_nm: Option<f64>,
    /// r F_req / (driven wheels): the equal share [N·m].
    pub mean_wheel_torque_nm: f64,
}

impl TractionState {
    /// The least normal force on any wheel [N] (0 when upper wheels are lifted).
    pub fn least_wheel_normal_n(&self) -> f64 {
        self.base.upper_wheel_normal_n.min(self.trailer.upper_wheel_normal_n)
    }

    /// The largest normal force on any wheel [N].
    pub fn most_wheel_normal_n(&self) -> f64 {
        self.base.lower_wheel_normal_n.max(self.trailer.lower_wheel_normal_n)
    }
}

fn driven_wheel_count(robot: &TractionRobot, cond: &TractionConditions) -> f64 {
    let modules = cond.driven.modules().iter().filter(|&&d| d).count() as f64;
    modules * f64::from(robot.wheels_per_module)
}

/// State without validation (inputs already checked).
fn state_unchecked(
    robot: &TractionRobot,
    cond: &TractionConditions,
    incline_rad: f64,
    press_force_n: f64,
) -> TractionState {
    let (sin, cos) = incline_sin_cos(incline_rad);
    let modules = contacts(robot, cond, cos, press_force_n);
    let w = f64::from(robot.wheels_per_leg());
    let mut normal_sum = 0.0;
    let mut driven_sum = 0.0;
    for m in &modules {
        let leg_pair = w * (m.upper_wheel_normal_n + m.lower_wheel_normal_n);
        normal_sum += leg_pair;
        if m.driven {
            driven_sum += leg_pair;
        }
    }
    let mass = robot.mass_kg();
    // eq 28: F_rr = C_rr Σ N
    let rolling = cond.rolling_resistance_coefficient * normal_sum;
    let gravity = mass * cond.gravity_m_s2 * sin;
    let inertial = mass * cond.acceleration_m_s2;
    // eq 30 (+ m a): Σ T_i ≥ F_rr + m g sin γ + m a
    let required = gravity + rolling + inertial;
    // eq 29: f_s,max = μ N, summed over the driven wheels
    let available = cond.friction_coefficient * driven_sum;
    let slip_margin = if required > 0.0 { available / required } else { f64::INFINITY };
    // eq 31: τ_i / r ≤ μ N_i for every driven wheel
    let mu = cond.friction_coefficient;
    let groups = driven_groups(&modules, w).map(|(c, n)| (c, mu * n));
    let wheel_torque = water_level(groups, required).map(|t| robot.wheel_radius_m * t);
    TractionState {
        incline_rad,
        press_force_per_leg_n: press_force_n,
        base: modules[0],
        trailer: modules[1],
        normal_force_sum_n: normal_sum,
        rolling_resistance_n: rolling,
        gravity_along_axis_n: gravity,
        inertial_force_n: inertial,
        required_traction_n: required,
        available_friction_n: available,
        slip_margin,
        wheel_torque_nm: wheel_torque,
        mean_wheel_torque_nm: robot.wheel_radius_m * required / driven_wheel_count(robot, cond),
    }
}

/// Normal forces and traction figures at inclination `incline_rad` [rad] with press force
/// `press_force_n` [N] on each leg (eqs 28-32; model in the module docs).
///
/// ```
/// use modyn::sizing::traction::*;
/// // 10 kg robot, 4 wheels per module, vertical pipe, μ = 0.5, no rolling resistance, g = 10:
/// let robot = TractionRobot { base_mass_kg: 5.0, trailer_mass_kg: 5.0, wheel_radius_m: 0.05, wheels_per_module: 4 };
/// let cond = TractionConditions { friction_coefficient: 0.5, rolling_resistance_coefficient: 0.0,
///     acceleration_m_s2: 0.0, gravity_m_s2: 10.0, driven: DrivenWheels::All };
/// let s = traction_state(&robot, &cond, std::f64::consts::FRAC_PI_2, 50.0).unwrap();
/// // 4 legs × 50 N, μ·200 N = 100 N = m g: exactly at the slip limit; 8 wheels share 100 N.
/// assert_eq!(s.base.upper_wheel_normal_n, 25.0);
/// assert_eq!(s.slip_margin, 1.0);
/// assert_eq!(s.wheel_torque_nm, Some(0.05 * 100.0 / 8.0));
/// ```
pub fn traction_state(
    robot: &TractionRobot,
    cond: &TractionConditions,
    incline_rad: f64,
    press_force_n: f64,
) -> Result<TractionState, TractionError> {
    robot.validate()?;
    cond.validate()?;
    check_incline(incline_rad)?;
    check_press(press_force_n)?;
    Ok(state_unchecked(robot, cond, incline_rad, press_force_n))
}

// ---------------------------------------------------------------------------------------------
// The least press force
// ---------------------------------------------------------------------------------------------

/// What climbing at one inclination needs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum ClimbRequirement {
    /// Possible. The state at the least press force per leg that avoids slip (its
    /// `press_force_per_leg_n`, 0 when gravity alone gives enough friction).
    Possible(Box<TractionState>),
    /// No press force avoids slip: pressing harder adds rolling resistance C_rr on all four
    /// legs faster than it adds friction μ on the driven legs (μ ≤ threshold), and gravity
    /// alone does not give enough friction.
    FrictionTooLow {
        /// μ given [1].
        friction_coefficient: f64,
        /// The press helps only for μ above 2 C_rr / (driven modules) [1].
        threshold_friction_coefficient: f64,
    },
}

/// The least press force per leg [N] that lets the robot climb at `incline_rad` without slip,
/// with the figures at that press; motor torque is not limited here (the state says what torque
/// it takes).
///
/// With S_i = max(2 F_n, W_i) the sum of module i's normal forces, the friction surplus
/// h(F_n) = μ Σ_driven S_i − C_rr Σ_all S_i − m (g sin γ + a) is piecewise linear in F_n with
/// breaks at W_i / 2; the least F_n ≥ 0 with h ≥ 0 is found exactly piece by piece. In a
/// vertical pipe F_n = m (g + a) / (2 μ n_d − 4 C_rr), n_d the number of driven modules.
pub fn climb_requirement(
    robot: &TractionRobot,
    cond: &TractionConditions,
    incline_rad: f64,
) -> Result<ClimbRequirement, TractionError> {
    robot.validate()?;
    cond.validate()?;
    check_incline(incline_rad)?;
    let (sin, cos) = incline_sin_cos(incline_rad);
    let g = cond.gravity_m_s2;
    let (mu, crr) = (cond.friction_coefficient, cond.rolling_resistance_coefficient);
    let driven = cond.driven.modules();
    let weights = [robot.base_mass_kg * g * cos, robot.trailer_mass_kg * g * cos];
    let demand = robot.mass_kg() * (g * sin + cond.acceleration_m_s2);
    // h(F) = μ Σ_driven max(2F, W_i) − C_rr Σ max(2F, W_i) − m (g sin γ + a)
    let surplus = |f: f64| {
        let mut h = -demand;
        for (w, d) in weights.iter().zip(driven) {
            let s = (2.0 * f).max(*w);
            h += if d { (mu - crr) * s } else { -crr * s };
        }
        h
    };
    let mut breaks = [0.0, 0.5 * weights[0].min(weights[1]), 0.5 * weights[0].max(weights[1]), f64::INFINITY];
    breaks.sort_by(f64::total_cmp);
    // The state at the root can still read "slips" by an ulp of round-off; step F up to the
    // first representable press at which the computed figures agree that it holds.
    let possible = |mut f: f64| {
        let mut s = state_unchecked(robot, cond, incline_rad, f);
        for _ in 0..64 {
            if f == 0.0 || (s.wheel_torque_nm.is_some() && s.slip_margin >= 1.0) {
                break;
            }
            f = f.next_up();
            s = state_unchecked(robot, cond, incline_rad, f);
        }
        ClimbRequirement::Possible(Box::new(s))
    };
    for piece in breaks.windows(2) {
        let (lo, hi) = (piece[0], piece[1]);
        let h_lo = surplus(lo);
        if h_lo >= 0.0 {
            return Ok(possible(lo));
        }
        // slope on (lo, hi): modules with W_i/2 ≤ lo have S_i = 2F
        let slope: f64 = weights
            .iter()
            .zip(driven)
            .filter(|(w, _)| 0.5 * **w <= lo)
            .map(|(_, d)| 2.0 * if d { mu - crr } else { -crr })
            .sum();
        if slope > 0.0 {
            let f = lo - h_lo / slope;
            if f <= hi {
                return Ok(possible(f));
            }
        }
    }
    let driven_modules = driven.iter().filter(|&&d| d).count() as f64;
    Ok(ClimbRequirement::FrictionTooLow {
        friction_coefficient: mu,
        threshold_friction_coefficient: 2.0 * crr / driven_modules,
    })
}

// ---------------------------------------------------------------------------------------------
// The steepest climbable inclination
// ---------------------------------------------------------------------------------------------

/// What stops the climb.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Limit {
    /// Every driven wheel in contact is at its friction limit μ N: more press or friction helps.
    Slip,
    /// Every driven wheel in contact is at the motors' torque: stronger motors help.
    Torque,
    /// Some wheels at each limit.
    SlipAndTorque,
}

/// The steepest inclination the robot climbs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InclineLimit {
    /// Every inclination from horizontal to vertical.
    UpToVertical,
    /// Every inclination from horizontal up to `incline_rad`, not just beyond it.
    UpTo {
        /// γ_max [rad].
        incline_rad: f64,
        /// Which limit binds just beyond γ_max.
        limited_by: Limit,
    },
    /// Not even a horizontal pipe.
    NotEvenHorizontal {
        /// Which limit binds at γ = 0.
        limited_by: Limit,
    },
}

impl InclineLimit {
    /// The steepest climbable inclination [deg]: 90 when every inclination climbs, None when not
    /// even a horizontal pipe does.
    pub fn steepest_deg(&self) -> Option<f64> {
        match self {
            InclineLimit::UpToVertical => Some(90.0),
            InclineLimit::UpTo { incline_rad, .. } => Some(incline_rad.to_degrees()),
            InclineLimit::NotEvenHorizontal { .. } => None,
        }
    }

    /// What stops the climb; None when nothing does up to vertical.
    pub fn limited_by(&self) -> Option<Limit> {
        match self {
            InclineLimit::UpToVertical => None,
            InclineLimit::UpTo { limited_by, .. } | InclineLimit::NotEvenHorizontal { limited_by } => Some(*limited_by),
        }
    }
}

/// Traction capacity Σ_driven min(τ_max / r, μ N) minus required traction, at γ [N]. ≥ 0: the
/// robot climbs (eqs 30, 31 with the motor limit).
fn margin_unchecked(
    robot: &TractionRobot,
    cond: &TractionConditions,
    incline_rad: f64,
    press_force_n: f64,
    max_wheel_torque_nm: f64,
) -> f64 {
    let s = state_unchecked(robot, cond, incline_rad, press_force_n);
    let w = f64::from(robot.wheels_per_leg());
    let cap_per_wheel = max_wheel_torque_nm / robot.wheel_radius_m;
    let capacity: f64 = driven_groups(&[s.base, s.trailer], w)
        .iter()
        .map(|&(c, n)| if c == 0.0 { 0.0 } else { c * cap_per_wheel.min(cond.friction_coefficient * n) })
        .sum();
    capacity - s.required_traction_n
}

/// Climb margin at `incline_rad`: what the driven wheels can deliver, each limited by friction
/// μ N and by the motor torque `max_wheel_torque_nm` / r, minus the required traction [N].
/// The robot climbs where it is ≥ 0.
pub fn climb_margin_n(
    robot: &TractionRobot,
    cond: &TractionConditions,
    incline_rad: f64,
    press_force_n: f64,
    max_wheel_torque_nm: f64,
) -> Result<f64, TractionError> {
    robot.validate()?;
    cond.validate()?;
    check_incline(incline_rad)?;
    check_press(press_force_n)?;
    check_torque(max_wheel_torque_nm)?;
    Ok(margin_unchecked(robot, cond, incline_rad, press_force_n, max_wheel_torque_nm))
}

/// On a piece of [0, π/2] where no contact or wheel limit switches, the climb margin is
/// p0 + p1 cos γ − m g sin γ. Returns (p0, p1) for the regime at cos γ = `u`, and whether
/// some driven wheel is friction-limited / torque-limited there.
fn margin_coefficients(
    robot: &TractionRobot,
    cond: &TractionConditions,
    press_force_n: f64,
    cap_per_wheel: f64,
    u: f64,
) -> ((f64, f64), (bool, bool)) {
    let g = cond.gravity_m_s2;
    let w = f64::from(robot.wheels_per_leg());
    let (mu, crr) = (cond.friction_coefficient, cond.rolling_resistance_coefficient);
    let mut p = (-robot.mass_kg() * cond.acceleration_m_s2, 0.0);
    let (mut slip, mut torque) = (false, false);
    let masses = [robot.base_mass_kg, robot.trailer_mass_kg];
    for (mass, driven) in masses.iter().zip(cond.driven.modules()) {
        let weight = mass * g; // W_i = weight · cos γ
        // leg normal forces as c0 + c1 cos γ, and their sum S_i
        let (upper, lower, sum) = if 2.0 * press_force_n >= weight * u {
            ((press_force_n, -0.5 * weight), (press_force_n, 0.5 * weight), (2.0 * press_force_n, 0.0))
        } else {
            ((0.0, 0.0), (0.0, weight), (0.0, weight))
        };
        p = (p.0 - crr * sum.0, p.1 - crr * sum.1);
        if driven {
            for leg in [upper, lower] {
                let per_wheel = (leg.0 + leg.1 * u) / w;
                if per_wheel <= 0.0 {
                    continue; // lifted: contributes nothing
                }
                if cap_per_wheel <= mu * per_wheel {
                    p.0 += w * cap_per_wheel;
                    torque = true;
                } else {
                    p = (p.0 + mu * leg.0, p.1 + mu * leg.1);
                    slip = true;
                }
            }
        }
    }
    (p, (slip, torque))
}

fn limit_from(flags: (bool, bool)) -> Limit {
    match flags {
        (true, true) => Limit::SlipAndTorque,
        (false, true) => Limit::Torque,
        _ => Limit::Slip,
    }
}

/// The largest x in [lo, hi] with f(x) ≥ 0, given f(lo) ≥ 0 > f(hi), by bisection.
fn bisect_last_nonnegative(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) >= 0.0 { lo = mid } else { hi = mid }
    }
    lo
}

/// The steepest inclination the robot climbs from horizontal on, with press force
/// `press_force_n` [N] per leg and at most `max_wheel_torque_nm` [N·m] on each driven wheel
/// (`f64::INFINITY`: friction only).
///
/// Closed form: cos γ values where a module's upper wheels lift off or a driven wheel switches
/// between its friction and torque limit cut [0, π/2] into pieces; on each the margin is
/// p0 + p1 cos γ − m g sin γ = p0 + R cos(γ + φ) with R = √(p1² + (m g)²), φ = atan2(m g, p1), so
/// its downward zero is γ = acos(−p0 / R) − φ. The first such zero is γ_max. The climbable set
/// need not be an interval, so "from horizontal on" matters: with high friction, one module
/// driven and its lower wheels at the motor torque, the weight that moves from the lower to the
/// friction-limited upper wheels near vertical can gain grip faster than the slope costs, and
/// the margin dips and recovers. A bisection guards the rare round-off miss at a piece
/// boundary; the tests cross-check against an independent grid-and-bisection root find.
pub fn max_climbable_incline(
    robot: &TractionRobot,
    cond: &TractionConditions,
    press_force_n: f64,
    max_wheel_torque_nm: f64,
) -> Result<InclineLimit, TractionError> {
    robot.validate()?;
    cond.validate()?;
    check_press(press_force_n)?;
    check_torque(max_wheel_torque_nm)?;
    let margin = |gamma: f64| margin_unchecked(robot, cond, gamma, press_force_n, max_wheel_torque_nm);
    let cap = max_wheel_torque_nm / robot.wheel_radius_m;
    if margin(0.0) < 0.0 {
        let (_, flags) = margin_coefficients(robot, cond, press_force_n, cap, 1.0);
        return Ok(InclineLimit::NotEvenHorizontal { limited_by: limit_from(flags) });
    }
    // breakpoints in u = cos γ
    let (g, mu) = (cond.gravity_m_s2, cond.friction_coefficient);
    let w = f64::from(robot.wheels_per_leg());
    let mut angles = vec![0.0, FRAC_PI_2];
    for (mass, driven) in [robot.base_mass_kg, robot.trailer_mass_kg].iter().zip(cond.driven.modules()) {
        let weight = mass * g;
        let mut us = vec![2.0 * press_force_n / weight];
        if driven && mu > 0.0 {
            let wheel_press = w * cap / mu; // leg normal force at which a wheel's two limits meet
            us.extend([2.0 * (press_force_n - wheel_press) / weight, 2.0 * (wheel_press - press_force_n) / weight]);
            us.push(wheel_press / weight);
        }
        angles.extend(us.into_iter().filter(|u| u.is_finite() && *u > 0.0 && *u < 1.0).map(f64::acos));
    }
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    let weight_along = robot.mass_kg() * g; // coefficient of −sin γ
    const EDGE_RAD: f64 = 1e-12; // a root this close outside a piece belongs to it (round-off of acos)
    for piece in angles.windows(2) {
        let (lo, hi) = (piece[0], piece[1]);
        if hi <= lo {
            continue;
        }
        let ((p0, p1), flags) = margin_coefficients(robot, cond, press_force_n, cap, (0.5 * (lo + hi)).cos());
        let r = p1.hypot(weight_along);
        let phi = weight_along.atan2(p1);
        let ratio = -p0 / r;
        if (-1.0..=1.0).contains(&ratio) {
            let theta0 = ratio.acos();
            // θ0 = π is a tangency from above (the margin touches 0 and recovers): not a limit
            if theta0 < std::f64::consts::PI {
                let mut gamma = theta0 - phi;
                if gamma >= lo - EDGE_RAD && gamma <= hi + EDGE_RAD {
                    // two Newton steps on p0 + p1 cos γ − m g sin γ polish the acos round-off
                    for _ in 0..2 {
                        let (s, c) = gamma.sin_cos();
                        let slope = -p1 * s - weight_along * c;
                        if slope != 0.0 {
                            gamma -= (p0 + p1 * c - weight_along * s) / slope;
                        }
                    }
                    let gamma = gamma.clamp(lo, hi);
                    return Ok(InclineLimit::UpTo { incline_rad: gamma, limited_by: limit_from(flags) });
                }
            }
        }
        if margin(hi) < 0.0 {
            let gamma = bisect_last_nonnegative(margin, lo, hi);
            return Ok(InclineLimit::UpTo { incline_rad: gamma, limited_by: limit_from(flags) });
        }
    }
    Ok(InclineLimit::UpToVertical)
}

// ---------------------------------------------------------------------------------------------
// Table over γ
// ---------------------------------------------------------------------------------------------

/// One inclination's traction figures: what the climb needs at the least press, and what the
/// spring's press gives.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TractionRow {
    /// γ [deg].
    pub incline_deg: f64,
    /// Least press force per leg that avoids slip [N]; None: no press is enough.
    pub min_press_force_per_leg_n: Option<f64>,
    /// Spring compression that gives it, x = F_n / (c k) [m].
    pub min_spring_compression_m: Option<f64>,
    /// Least wheel normal force at that press [N] (upper wheels; 0 when lifted).
    pub min_press_least_wheel_normal_n: Option<f64>,
    /// Largest wheel normal force at that press [N] (lower wheels).
    pub min_press_most_wheel_normal_n: Option<f64>,
    /// Required traction at that press [N].
    pub min_press_required_traction_n: Option<f64>,
    /// Torque per driven wheel at that press [N·m] (every wheel at its friction limit).
    pub min_press_wheel_torque_nm: Option<f64>,
    /// The spring's press force per leg, c k x [N].
    pub press_force_per_leg_n: f64,
    /// Least wheel normal force with that press [N].
    pub least_wheel_normal_n: f64,
    /// Largest wheel normal force with that press [N].
    pub most_wheel_normal_n: f64,
    /// Rolling resistance with that press (eq 28) [N].
    pub rolling_resistance_n: f64,
    /// Required traction with that press (eq 30) [N].
    pub required_traction_n: f64,
    /// Friction available on the driven wheels with that press (eq 29) [N].
    pub available_friction_n: f64,
    /// available friction / required traction [1] (∞ when nothing is required).
    pub slip_margin: f64,
    /// Torque per driven wheel with that press [N·m]; None: the wheels slip.
    pub wheel_torque_nm: Option<f64>,
    /// Motor torque / torque per driven wheel [1]; None: the wheels slip.
    pub torque_margin: Option<f64>,
    /// No slip and enough torque.
    pub climbs: bool,
}

/// Traction figures over γ = 0°, step, 2·step, …, 90° (90° always included).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TractionTable {
    /// The robot.
    pub robot: TractionRobot,
    /// The conditions.
    pub conditions: TractionConditions,
    /// The wall press.
    pub wall_press: WallPress,
    /// c of F_n = c k x [1].
    pub mechanism_constant: f64,
    /// Motor torque available per driven wheel [N·m].
    pub max_wheel_torque_nm: f64,
    /// Step between rows [deg].
    pub step_deg: f64,
    /// Steepest inclination climbable with the spring's press and the motors.
    pub incline_limit: InclineLimit,
    /// One row per inclination.
    pub rows: Vec<TractionRow>,
}

/// The traction figures at one inclination `incline_deg` [deg] (what `modyn traction MODEL
/// --incline-deg DEG` prints), with the press force of `wall_press` and motor torque
/// `max_wheel_torque_nm` [N·m] per driven wheel.
///
/// ```
/// use modyn::sizing::traction::TractionInputs;
/// let robot = modyn::input::builtin::articulated_inspection();
/// let row = TractionInputs::from_vehicle(&robot).unwrap().row(0.0).unwrap();
/// assert!(row.min_press_force_per_leg_n.is_some()); // a horizontal pipe is easy
/// ```
pub fn traction_row(
    robot: &TractionRobot,
    cond: &TractionConditions,
    wall_press: &WallPress,
    max_wheel_torque_nm: f64,
    incline_deg: f64,
) -> Result<TractionRow, TractionError> {
    wall_press.validate()?;
    check_torque(max_wheel_torque_nm)?;
    check("incline_deg", incline_deg, (0.0..=90.0).contains(&incline_deg), "0 <= γ <= 90°")?;
    let incline_rad = incline_deg_to_rad(incline_deg);
    let need = match climb_requirement(robot, cond, incline_rad)? {
        ClimbRequirement::Possible(s) => Some(*s),
        ClimbRequirement::FrictionTooLow { .. } => None,
    };
    let press = wall_press.press_force_n();
    let s = traction_state(robot, cond, incline_rad, press)?;
    let torque_margin = s.wheel_torque_nm.map(|t| if t > 0.0 { max_wheel_torque_nm / t } else { f64::INFINITY });
    Ok(TractionRow {
        incline_deg,
        min_press_force_per_leg_n: need.map(|n| n.press_force_per_leg_n),
        min_spring_compression_m: need.map(|n| wall_press.compression_for_press_m(n.press_force_per_leg_n)),
        min_press_least_wheel_normal_n: need.map(|n| n.least_wheel_normal_n()),
        min_press_most_wheel_normal_n: need.map(|n| n.most_wheel_normal_n()),
        min_press_required_traction_n: need.map(|n| n.required_traction_n),
        min_press_wheel_torque_nm: need.and_then(|n| n.wheel_torque_nm),
        press_force_per_leg_n: press,
        least_wheel_normal_n: s.least_wheel_normal_n(),
        most_wheel_normal_n: s.most_wheel_normal_n(),
        rolling_resistance_n: s.rolling_resistance_n,
        required_traction_n: s.required_traction_n,
        available_friction_n: s.available_friction_n,
        slip_margin: s.slip_margin,
        wheel_torque_nm: s.wheel_torque_nm,
        torque_margin,
        climbs: s.wheel_torque_nm.is_some_and(|t| t <= max_wheel_torque_nm),
    })
}

/// The finest table step [deg]: 90 001 rows.
pub const MIN_STEP_DEG: f64 = 0.001;

/// [`traction_row`] at γ = 0°, `step_deg`, 2·`step_deg`, … and 90°, with the steepest
/// climbable inclination.
///
/// ```
/// use modyn::sizing::traction::TractionInputs;
/// let robot = modyn::input::builtin::articulated_inspection();
/// let inputs = TractionInputs::from_vehicle(&robot).unwrap();
/// let table = inputs.table(15.0).unwrap(); // 0°, 15°, …, 90°
/// assert_eq!(table.rows.len(), 7);
/// ```
pub fn traction_table(
    robot: &TractionRobot,
    cond: &TractionConditions,
    wall_press: &WallPress,
    max_wheel_torque_nm: f64,
    step_deg: f64,
) -> Result<TractionTable, TractionError> {
    check("step_deg", step_deg, (MIN_STEP_DEG..=90.0).contains(&step_deg), "0.001° <= step <= 90°")?;
    wall_press.validate()?;
    let steps = (90.0 / step_deg + 1e-9).floor() as usize; // 1e-9: 90/step rounding just below an integer
    let mut inclines: Vec<f64> = (0..=steps).map(|k| (k as f64 * step_deg).min(90.0)).collect();
    if *inclines.last().expect("at least 0°") < 90.0 - 1e-9 {
        inclines.push(90.0);
    } else {
        *inclines.last_mut().expect("at least 0°") = 90.0;
    }
    let rows = inclines
        .into_iter()
        .map(|d| traction_row(robot, cond, wall_press, max_wheel_torque_nm, d))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(TractionTable {
        robot: *robot,
        conditions: *cond,
        wall_press: *wall_press,
        mechanism_constant: wall_press.mechanism_constant(),
        max_wheel_torque_nm,
        step_deg,
        incline_limit: max_climbable_incline(robot, cond, wall_press.press_force_n(), max_wheel_torque_nm)?,
        rows,
    })
}

mod inputs;
pub use inputs::{MissingTable, TractionInputs, TractionOverrides};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::papers::seed001::{paper_001_robot, paper_001_vertical_pipe};
    use approx::assert_relative_eq;

    /// Arithmetic of a few roundings: a handful of operations on O(1..100) numbers.
    const TOL_ARITH: f64 = 1e-12;
    /// Central difference with h = 1e-6 rad: truncation ~h²·f''' ≈ 1e-12, round-off
    /// ~ε·s/h ≈ 1e-11 relative.
    const TOL_FD: f64 = 1e-8;
    /// Two root finders on the same margin function: both resolve γ to ~1e-15 rad; 1e-12 allows
    /// for the margin's own round-off (~1e-13 N over a slope of ~100 N/rad).
    const TOL_ROOT_RAD: f64 = 1e-12;

    /// The shipped model's press (k = 7889 N/m, x = 0.0169 m as designed, L1 = 0.04 m, L2 = 0.06 m,
    /// α = 30°, β = 40°, μ_s = 0.1).
    fn press() -> WallPress {
        crate::input::builtin::articulated_inspection().wall_press.expect("the shipped model has one")
    }

    fn robot() -> TractionRobot {
        paper_001_robot()
    }

    fn cond(mu: f64, crr: f64, a: f64, driven: DrivenWheels) -> TractionConditions {
        TractionConditions {
            friction_coefficient: mu,
            rolling_resistance_coefficient: crr,
            acceleration_m_s2: a,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
            driven,
        }
    }

    // ---- wall press -----------------------------------------------------------------------

    #[test]
    fn mechanism_constant_equals_a_finite_difference_of_the_linkage() {
        // −ds/dy from the closure s(α) = L1 cos α + √(ℓ² − L1² sin² α), y(α) = (L1 + L2) sin α,
        // times the slider's friction factor cos β / (cos β + μ_s sin β)
        for (alpha_deg, beta_deg, mu) in [(30.0, 40.0, 0.1), (10.0, 70.0, 0.0), (60.0, 20.0, 0.3), (45.0, 45.0, 0.2)] {
            let p = WallPress {
                arm_angle_rad: f64::to_radians(alpha_deg),
                rod_angle_rad: f64::to_radians(beta_deg),
                slider_friction_coefficient: mu,
                ..press()
            };
            p.validate().unwrap();
            let (l1, l2, rod) = (p.pivot_to_rod_joint_m, p.rod_joint_to_wheel_m, p.rod_length_m());
            let s = |a: f64| l1 * a.cos() + (rod * rod - (l1 * a.sin()).powi(2)).sqrt();
            let y = |a: f64| (l1 + l2) * a.sin();
            let (a, h) = (p.arm_angle_rad, 1e-6);
            let ratio = -(s(a + h) - s(a - h)) / (y(a + h) - y(a - h));
            let beta = p.rod_angle_rad;
            let c_fd = ratio * beta.cos() / (beta.cos() + mu * beta.sin());
            assert_relative_eq!(p.mechanism_constant(), c_fd, max_relative = TOL_FD);
        }
    }

    #[test]
    fn mechanism_constant_equals_the_arms_moment_balance() {
        // Newton route: rod force from the slider's axial balance, its moment about O by a 2-D
        // cross product of coordinates, the wall force (radial, at W) from the moment balance.
        let p = press();
        let (alpha, beta, mu) = (p.arm_angle_rad, p.rod_angle_rad, p.slider_friction_coefficient);
        let spring = 1.0;
        let rod_force = spring / (beta.cos() + mu * beta.sin());
        let a = [p.pivot_to_rod_joint_m * alpha.cos(), p.pivot_to_rod_joint_m * alpha.sin()];
        let slider = [a[0] + p.rod_length_m() * beta.cos(), 0.0];
        let len = ((a[0] - slider[0]).powi(2) + a[1].powi(2)).sqrt();
        let on_arm = [rod_force * (a[0] - slider[0]) / len, rod_force * a[1] / len]; // pushes A away from S
        let moment = a[0] * on_arm[1] - a[1] * on_arm[0];
        let wheel_x = (p.pivot_to_rod_joint_m + p.rod_joint_to_wheel_m) * alpha.cos();
        let wall_force = moment / wheel_x; // the wall's force −F_n ŷ at W balances it
        assert_relative_eq!(p.mechanism_constant(), wall_force / spring, max_relative = TOL_ARITH);
    }

    #[test]
    fn papers_constant_is_the_force_perpendicular_to_the_arm() {
        for alpha_deg in [5.0, 30.0, 45.0, 80.0] {
            let p = WallPress { arm_angle_rad: f64::to_radians(alpha_deg), ..press() };
            assert_relative_eq!(
                p.paper_mechanism_constant(),
                p.mechanism_constant() * p.arm_angle_rad.cos(),
                max_relative = TOL_ARITH
            );
        }
    }

    #[test]
    fn press_force_and_compression_are_inverse() {
        let p = press();
        let f = p.press_force_n();
        assert_relative_eq!(f, p.mechanism_constant() * 7889.0 * 0.0169, max_relative = TOL_ARITH);
        assert_relative_eq!(p.compression_for_press_m(f), 0.0169, max_relative = TOL_ARITH);
    }

    #[test]
    fn wall_press_validator_names_the_field() {
        let cases: [(WallPress, &str, f64); 7] = [
            (WallPress { spring_stiffness_n_per_m: 0.0, ..press() }, "spring_stiffness_n_per_m", 0.0),
            (WallPress { spring_compression_m: -1e-3, ..press() }, "spring_compression_m", -1e-3),
            (WallPress { pivot_to_rod_joint_m: f64::NAN, ..press() }, "pivot_to_rod_joint_m", f64::NAN),
            (WallPress { rod_joint_to_wheel_m: -0.1, ..press() }, "rod_joint_to_wheel_m", -0.1),
            (WallPress { arm_angle_rad: FRAC_PI_2, ..press() }, "arm_angle_rad", FRAC_PI_2),
            (WallPress { rod_angle_rad: 0.0, ..press() }, "rod_angle_rad", 0.0),
            (
                WallPress { slider_friction_coefficient: f64::INFINITY, ..press() },
                "slider_friction_coefficient",
                f64::INFINITY,
            ),
        ];
        for (p, name, v) in cases {
            match p.validate() {
                Err(TractionError::OutOfRange { field, value, .. }) => {
                    assert_eq!(field, name);
                    assert!(value == v || (value.is_nan() && v.is_nan()));
                }
                other => panic!("{name}: expected OutOfRange, got {other:?}"),
            }
        }
        let msg = WallPress { arm_angle_rad: 2.0, ..press() }.validate().unwrap_err().to_string();
        assert!(msg.contains("arm_angle_rad") && msg.contains('2') && msg.contains("π/2"), "{msg}");
    }

    // ---- robot and conditions -------------------------------------------------------------

    #[test]
    fn input_validators_name_the_field() {
        let bad = TractionRobot { wheels_per_module: 3, ..robot() };
        assert_eq!(bad.validate(), Err(TractionError::WheelCount { value: 3 }));
        let bad = TractionRobot { base_mass_kg: -1.0, ..robot() };
        assert!(matches!(bad.validate(), Err(TractionError::OutOfRange { field: "base_mass_kg", .. })));
        let c = cond(0.5, 5.0, 0.0, DrivenWheels::All); // C_rr in percent by mistake
        assert!(matches!(c.validate(), Err(TractionError::OutOfRange { field: "rolling_resistance_coefficient", .. })));
        let c = cond(0.5, 0.05, 0.0, DrivenWheels::All);
        let e = traction_state(&robot(), &c, 2.0, 0.0).unwrap_err();
        assert!(matches!(e, TractionError::OutOfRange { field: "incline_rad", .. }));
        let e = climb_margin_n(&robot(), &c, 0.0, 0.0, f64::NAN).unwrap_err();
        assert!(matches!(e, TractionError::OutOfRange { field: "max_wheel_torque_nm", .. }));
    }

    #[test]
    fn from_vehicle_takes_module_masses_with_wheels() {
        let v = crate::input::builtin::articulated_inspection();
        let r = TractionRobot::from_vehicle(&v);
        assert_eq!((r.mass_kg(), r.wheel_radius_m, r.wheels_per_module), (9.0, 0.05, 4));
        r.validate().unwrap();
    }

    // ---- limiting cases -------------------------------------------------------------------

    #[test]
    fn ninety_degrees_in_degrees_is_exactly_vertical() {
        assert_eq!(incline_deg_to_rad(90.0), FRAC_PI_2);
        assert_eq!(incline_sin_cos(FRAC_PI_2), (1.0, 0.0));
    }

    #[test]
    fn horizontal_pipe_without_losses_needs_nothing() {
        let c = cond(0.5, 0.0, 0.0, DrivenWheels::All);
        let ClimbRequirement::Possible(s) = climb_requirement(&robot(), &c, 0.0).unwrap() else { panic!() };
        assert_eq!(s.press_force_per_leg_n, 0.0);
        assert_eq!(s.required_traction_n, 0.0);
        assert_eq!(s.wheel_torque_nm, Some(0.0));
        assert_eq!(s.slip_margin, f64::INFINITY);
        // the module rests on its lower wheels: m_i g / 2 each, upper lifted
        assert!(s.base.upper_wheels_lifted && s.base.upper_wheel_normal_n == 0.0);
        assert_relative_eq!(s.base.lower_wheel_normal_n, 4.98 * STANDARD_GRAVITY_M_S2 / 2.0, max_relative = TOL_ARITH);
    }

    #[test]
    fn horizontal_pipe_with_rolling_resistance_drives_on_the_lower_wheels() {
        // no press: F_req = C_rr m g + m a; μ m g covers it; the 4 lower wheels of the 8 take it all
        let (crr, a) = (0.05, 0.2);
        let c = cond(0.5, crr, a, DrivenWheels::All);
        let ClimbRequirement::Possible(s) = climb_requirement(&robot(), &c, 0.0).unwrap() else { panic!() };
        let m = robot().mass_kg();
        let req = crr * m * STANDARD_GRAVITY_M_S2 + m * a;
        assert_eq!(s.press_force_per_leg_n, 0.0);
        assert_relative_eq!(s.required_traction_n, req, max_relative = TOL_ARITH);
        assert_relative_eq!(s.slip_margin, 0.5 * m * STANDARD_GRAVITY_M_S2 / req, max_relative = TOL_ARITH);
        assert_relative_eq!(s.wheel_torque_nm.unwrap(), 0.05 * req / 4.0, max_relative = TOL_ARITH);
        assert_relative_eq!(s.mean_wheel_torque_nm, 0.05 * req / 8.0, max_relative = TOL_ARITH);
    }

    #[test]
    fn horizontal_pipe_with_one_module_driven_and_low_friction_needs_press() {
        // μ m_b g < C_rr m g + m a: gravity alone is not enough. Above F = W/2 both legs touch
        // and h(F) = 2F(μ − 2 C_rr) − m a (equal modules), so F = m a / (2(μ − 2 C_rr)) if > W/2.
        let (mu, crr, a) = (0.3, 0.1, 2.0);
        let c = cond(mu, crr, a, DrivenWheels::Base);
        let r = robot();
        let ClimbRequirement::Possible(s) = climb_requirement(&r, &c, 0.0).unwrap() else { panic!() };
        let f = r.mass_kg() * a / (2.0 * (mu - 2.0 * crr));
        assert!(f > 0.5 * r.base_mass_kg * STANDARD_GRAVITY_M_S2);
        assert_relative_eq!(s.press_force_per_leg_n, f, max_relative = TOL_ARITH);
        assert_relative_eq!(s.slip_margin, 1.0, max_relative = TOL_ARITH);
    }

    #[test]
    fn vertical_pipe_closed_forms() {
        // W = 0: N = F/w on every wheel; F = m(g + a)/(2 k μ − 4 C_rr), k driven modules;
        // F_req = μ·2kF; τ = r F_req / (4k)
        let r = robot();
        for (mu, crr, a, driven, k) in
            [(0.5, 0.05, 0.0, DrivenWheels::All, 2.0), (0.8, 0.02, 0.5, DrivenWheels::Trailer, 1.0)]
        {
            let c = cond(mu, crr, a, driven);
            let ClimbRequirement::Possible(s) = climb_requirement(&r, &c, FRAC_PI_2).unwrap() else { panic!() };
            let m = r.mass_kg();
            let f = m * (STANDARD_GRAVITY_M_S2 + a) / (2.0 * k * mu - 4.0 * crr);
            assert_relative_eq!(s.press_force_per_leg_n, f, max_relative = TOL_ARITH);
            assert_eq!(s.base.upper_wheel_normal_n, s.base.lower_wheel_normal_n);
            assert_relative_eq!(s.base.upper_wheel_normal_n, f / 2.0, max_relative = TOL_ARITH);
            assert_relative_eq!(s.required_traction_n, mu * 2.0 * k * f, max_relative = TOL_ARITH);
            assert_relative_eq!(
                s.wheel_torque_nm.unwrap(),
                0.05 * mu * 2.0 * k * f / (4.0 * k),
                max_relative = TOL_ARITH
            );
            assert_eq!(s.gravity_along_axis_n, m * STANDARD_GRAVITY_M_S2);
        }
    }

    #[test]
    fn impossible_cases_are_results_not_nan() {
        let r = robot();
        // μ ≤ C_rr with all driven, vertical: pressing never helps
        let c = cond(0.04, 0.05, 0.0, DrivenWheels::All);
        assert_eq!(
            climb_requirement(&r, &c, FRAC_PI_2).unwrap(),
            ClimbRequirement::FrictionTooLow { friction_coefficient: 0.04, threshold_friction_coefficient: 0.05 }
        );
        // μ = 0
        let c = cond(0.0, 0.0, 0.0, DrivenWheels::All);
        assert!(matches!(climb_requirement(&r, &c, 0.3).unwrap(), ClimbRequirement::FrictionTooLow { .. }));
        let s = traction_state(&r, &c, 0.3, 100.0).unwrap();
        assert_eq!((s.slip_margin, s.wheel_torque_nm), (0.0, None));
        // no torque: not even horizontal (rolling resistance)
        let c = cond(0.5, 0.05, 0.0, DrivenWheels::All);
        assert_eq!(
            max_climbable_incline(&r, &c, 50.0, 0.0).unwrap(),
            InclineLimit::NotEvenHorizontal { limited_by: Limit::Torque }
        );
        // no friction to speak of: slips at once
        let c = cond(1e-3, 0.05, 0.0, DrivenWheels::All);
        assert_eq!(
            max_climbable_incline(&r, &c, 50.0, f64::INFINITY).unwrap(),
            InclineLimit::NotEvenHorizontal { limited_by: Limit::Slip }
        );
    }

    #[test]
    fn sweep_is_finite_everywhere() {
        let r = robot();
        for mu in [0.0, 0.05, 0.5, 2.0] {
            for crr in [0.0, 0.05, 0.5] {
                for driven in [DrivenWheels::All, DrivenWheels::Base, DrivenWheels::Trailer] {
                    let c = cond(mu, crr, 0.3, driven);
                    let t = traction_table(&r, &c, &press(), 1.0, 5.0).unwrap();
                    for row in &t.rows {
                        let opt = [
                            row.min_press_force_per_leg_n,
                            row.min_spring_compression_m,
                            row.min_press_least_wheel_normal_n,
                            row.min_press_most_wheel_normal_n,
                            row.min_press_required_traction_n,
                            row.min_press_wheel_torque_nm,
                            row.wheel_torque_nm,
                        ];
                        let plain = [
                            row.press_force_per_leg_n,
                            row.least_wheel_normal_n,
                            row.most_wheel_normal_n,
                            row.rolling_resistance_n,
                            row.required_traction_n,
                            row.available_friction_n,
                        ];
                        assert!(opt.iter().flatten().chain(&plain).all(|x| x.is_finite()), "{row:?}");
                        assert!(!row.slip_margin.is_nan() && row.torque_margin.is_none_or(|x| !x.is_nan()));
                    }
                }
            }
        }
    }

    // ---- minimum press ----------------------------------------------------------------------

    #[test]
    fn least_press_is_exactly_at_the_slip_limit() {
        // inclined, unequal modules, each driven set: slip margin 1 at F*, below 1 just under it
        let r = TractionRobot { base_mass_kg: 6.0, trailer_mass_kg: 3.0, ..robot() };
        for driven in [DrivenWheels::All, DrivenWheels::Base, DrivenWheels::Trailer] {
            for gamma_deg in [10.0, 35.0, 60.0, 85.0] {
                let c = cond(0.6, 0.04, 0.3, driven);
                let gamma = f64::to_radians(gamma_deg);
                let ClimbRequirement::Possible(s) = climb_requirement(&r, &c, gamma).unwrap() else { panic!() };
                let f = s.press_force_per_leg_n;
                if f > 0.0 {
                    assert_relative_eq!(s.slip_margin, 1.0, max_relative = TOL_ARITH);
                    let below = traction_state(&r, &c, gamma, f * (1.0 - 1e-9)).unwrap();
                    assert!(below.slip_margin < 1.0, "{driven:?} {gamma_deg}°");
                } else {
                    assert!(s.slip_margin >= 1.0);
                }
            }
        }
    }

    #[test]
    fn water_filled_torque_is_the_least_torque_that_climbs() {
        // climbs (margin ≥ 0) with τ_max = wheel torque, not with 1e-9 less
        let r = TractionRobot { base_mass_kg: 6.0, trailer_mass_kg: 3.0, ..robot() };
        let c = cond(0.6, 0.04, 0.3, DrivenWheels::All);
        for (gamma_deg, f) in [(20.0, 10.0), (20.0, 40.0), (50.0, 80.0), (80.0, 120.0)] {
            let gamma = f64::to_radians(gamma_deg);
            let s = traction_state(&r, &c, gamma, f).unwrap();
            let t = s.wheel_torque_nm.unwrap();
            let scale = s.required_traction_n;
            assert!(climb_margin_n(&r, &c, gamma, f, t).unwrap() >= -TOL_ARITH * scale);
            assert!(climb_margin_n(&r, &c, gamma, f, t * (1.0 - 1e-9)).unwrap() < 0.0);
            assert!(t >= s.mean_wheel_torque_nm * (1.0 - TOL_ARITH));
        }
    }

    // ---- steepest incline ---------------------------------------------------------------------

    /// Independent route: sample the margin on a grid, take the first sample below zero and
    /// bisect the bracket.
    fn steepest_by_bisection(r: &TractionRobot, c: &TractionConditions, f: f64, t: f64) -> Option<f64> {
        let m = |g: f64| climb_margin_n(r, c, g, f, t).unwrap();
        let n = 4096;
        let mut prev = 0.0;
        for k in 1..=n {
            let g = FRAC_PI_2 * k as f64 / n as f64;
            if m(g) < 0.0 {
                let (mut lo, mut hi) = (prev, g);
                while hi - lo > 1e-15 {
                    let mid = 0.5 * (lo + hi);
                    if m(mid) >= 0.0 { lo = mid } else { hi = mid }
                }
                return Some(lo);
            }
            prev = g;
        }
        None
    }

    #[test]
    fn steepest_incline_closed_form_matches_bisection() {
        let equal = robot();
        let unequal = TractionRobot { base_mass_kg: 6.0, trailer_mass_kg: 3.0, ..robot() };
        let mut interior = 0;
        for r in [equal, unequal] {
            for driven in [DrivenWheels::All, DrivenWheels::Base, DrivenWheels::Trailer] {
                for (mu, crr) in [(0.3, 0.0), (0.5, 0.05), (1.0, 0.02), (0.12, 0.1)] {
                    for f in [0.0, 15.0, 40.0, 90.0] {
                        for t in [0.2, 0.6, f64::INFINITY] {
                            let c = cond(mu, crr, 0.2, driven);
                            let closed = max_climbable_incline(&r, &c, f, t).unwrap();
                            let bisected = steepest_by_bisection(&r, &c, f, t);
                            match (closed, bisected) {
                                (InclineLimit::UpTo { incline_rad, .. }, Some(b)) => {
                                    interior += 1;
                                    assert!(
                                        (incline_rad - b).abs() < TOL_ROOT_RAD,
                                        "{r:?} {c:?} F={f} τ={t}: {incline_rad} vs {b}"
                                    );
                                }
                                (InclineLimit::UpToVertical, None) => {}
                                (InclineLimit::NotEvenHorizontal { .. }, _) => {
                                    assert!(climb_margin_n(&r, &c, 0.0, f, t).unwrap() < 0.0)
                                }
                                other => panic!("{r:?} {c:?} F={f} τ={t}: {other:?}"),
                            }
                        }
                    }
                }
            }
        }
        assert!(interior > 50, "only {interior} interior limits: the grid tests too little");
    }

    #[test]
    fn steepest_incline_friction_limited_closed_form() {
        // all driven, equal modules, torque unlimited, press above half the weight at γ = 0:
        // margin = 4F(μ − C_rr) − m a − m g sin γ, so sin γ_max = (4F(μ − C_rr) − m a) / (m g)
        let r = robot();
        let (mu, crr, a, f) = (0.5, 0.05, 0.1, 40.0);
        assert!(2.0 * f >= 4.98 * STANDARD_GRAVITY_M_S2);
        let c = cond(mu, crr, a, DrivenWheels::All);
        let m = r.mass_kg();
        let expect = ((4.0 * f * (mu - crr) - m * a) / (m * STANDARD_GRAVITY_M_S2)).asin();
        let InclineLimit::UpTo { incline_rad, limited_by } = max_climbable_incline(&r, &c, f, f64::INFINITY).unwrap()
        else {
            panic!()
        };
        assert_relative_eq!(incline_rad, expect, max_relative = TOL_ARITH);
        assert_eq!(limited_by, Limit::Slip);
    }

    #[test]
    fn steepest_incline_torque_limited_closed_form() {
        // plenty of friction, all driven: m g sin γ + C_rr (4F) + m a = 8 τ/r (contact regime)
        let r = robot();
        let (crr, a, f, tau) = (0.05, 0.0, 60.0, 0.4);
        let c = cond(2.0, crr, a, DrivenWheels::All);
        let m = r.mass_kg();
        let expect = ((8.0 * tau / 0.05 - 4.0 * crr * f - m * a) / (m * STANDARD_GRAVITY_M_S2)).asin();
        let InclineLimit::UpTo { incline_rad, limited_by } = max_climbable_incline(&r, &c, f, tau).unwrap() else {
            panic!()
        };
        assert_relative_eq!(incline_rad, expect, max_relative = TOL_ARITH);
        assert_eq!(limited_by, Limit::Torque);
    }

    #[test]
    fn climbable_set_can_have_a_gap_and_the_first_crossing_counts() {
        // Base driven, μ = 2, C_rr = 0, F = 26 N, τ_max = 1.25 N·m (25 N per wheel), G = m_b g.
        // Upper wheels friction-limited (μ(F − W/2)), lower ones at the torque (2·25 N):
        // margin = 102 − G cos γ − 2G sin γ, whose minimum 102 − √5 G = −7.2 N lies near 63°;
        // at 87.6° the upper wheels reach the torque too and margin = 100 − 2G sin γ ≥ 2.3 N.
        let r = robot();
        let c = cond(2.0, 0.0, 0.0, DrivenWheels::Base);
        let (f, tau) = (26.0, 1.25);
        let m = |g: f64| climb_margin_n(&r, &c, g, f, tau).unwrap();
        let InclineLimit::UpTo { incline_rad, limited_by } = max_climbable_incline(&r, &c, f, tau).unwrap() else {
            panic!("{:?}", max_climbable_incline(&r, &c, f, tau))
        };
        assert!(m(0.0) >= 0.0 && m(incline_rad + 1e-6) < 0.0);
        assert!(m(63f64.to_radians()) < 0.0 && m(FRAC_PI_2) > 0.0, "vertical is climbable again");
        assert_eq!(limited_by, Limit::SlipAndTorque);
        let g = 4.98 * STANDARD_GRAVITY_M_S2;
        let (p0, p1, cc) = (102.0, -g, 2.0 * g);
        let expect = (-p0 / p1.hypot(cc)).acos() - cc.atan2(p1);
        assert_relative_eq!(incline_rad, expect, max_relative = TOL_ARITH);
        assert!((incline_rad - steepest_by_bisection(&r, &c, f, tau).unwrap()).abs() < TOL_ROOT_RAD);
    }

    // ---- table ----------------------------------------------------------------------------

    #[test]
    fn table_rows_cover_zero_to_ninety() {
        let r = robot();
        let c = cond(0.5, 0.05, 0.0, DrivenWheels::All);
        let t = traction_table(&r, &c, &press(), 1.0, 10.0).unwrap();
        let deg: Vec<f64> = t.rows.iter().map(|row| row.incline_deg).collect();
        assert_eq!(deg, (0..=9).map(|k| f64::from(k) * 10.0).collect::<Vec<_>>());
        let t = traction_table(&r, &c, &press(), 1.0, 7.0).unwrap();
        assert_eq!(t.rows.len(), 14);
        assert_eq!(t.rows.last().unwrap().incline_deg, 90.0);
        assert_eq!(t.rows[12].incline_deg, 84.0);
        // the least press grows with γ (all driven, equal modules)
        let presses: Vec<f64> = t.rows.iter().map(|row| row.min_press_force_per_leg_n.unwrap()).collect();
        assert!(presses.windows(2).all(|w| w[1] >= w[0]), "{presses:?}");
        // the 90° row equals the vertical closed form
        let vertical = t.rows.last().unwrap();
        let f = r.mass_kg() * STANDARD_GRAVITY_M_S2 / (4.0 * 0.5 - 4.0 * 0.05);
        assert_relative_eq!(vertical.min_press_force_per_leg_n.unwrap(), f, max_relative = TOL_ARITH);
        assert_relative_eq!(
            vertical.min_spring_compression_m.unwrap(),
            f / (press().mechanism_constant() * 7889.0),
            max_relative = TOL_ARITH
        );
        // rows agree with the incline limit: climbs up to γ_max, not beyond
        if let InclineLimit::UpTo { incline_rad, .. } = t.incline_limit {
            for row in &t.rows {
                assert_eq!(row.climbs, row.incline_deg.to_radians() <= incline_rad, "{row:?}");
            }
        }
        assert!(traction_table(&r, &c, &press(), 1.0, 0.0).is_err());
        assert!(matches!(
            traction_row(&r, &c, &press(), 1.0, 91.0),
            Err(TractionError::OutOfRange { field: "incline_deg", .. })
        ));
    }

    // ---- the paper's robot in a vertical pipe -------------------------------------------

    #[test]
    fn paper_vertical_pipe_equals_the_hand_closed_form() {
        // τ = r m g μ / (n_d (μ − 2 C_rr / k)), m = 2 (4.5 + 4·0.12) = 9.96 kg
        let p = paper_001_vertical_pipe();
        let (g, r, m, mu, crr) = (STANDARD_GRAVITY_M_S2, 0.05, 9.96, 0.5, 0.05);
        assert_relative_eq!(p.robot.mass_kg(), m, max_relative = TOL_ARITH);
        let all = r * m * g * mu / (8.0 * (mu - crr));
        assert_relative_eq!(p.all_driven.wheel_torque_nm, all, max_relative = TOL_ARITH);
        assert_relative_eq!(p.all_driven.leg_shaft_torque_nm, 2.0 * all, max_relative = TOL_ARITH);
        assert_relative_eq!(p.all_driven.press_force_per_leg_n, m * g / (4.0 * (mu - crr)), max_relative = TOL_ARITH);
        assert_relative_eq!(p.all_driven.wheel_normal_n, m * g / (8.0 * (mu - crr)), max_relative = TOL_ARITH);
        let one = r * m * g * mu / (4.0 * (mu - 2.0 * crr));
        assert_relative_eq!(p.one_module_driven.wheel_torque_nm, one, max_relative = TOL_ARITH);
        assert_relative_eq!(p.paper_over_modyn, 2.0 / all, max_relative = TOL_ARITH);
        // the numbers quoted in docs/drafts/traction-errata.md
        assert_eq!(format!("{:.4}", p.all_driven.wheel_torque_nm), "0.6783");
        assert_eq!(format!("{:.4}", p.one_module_driven.wheel_torque_nm), "1.5262");
        assert_eq!(format!("{:.2}", p.paper_over_modyn), "2.95");
    }
}
