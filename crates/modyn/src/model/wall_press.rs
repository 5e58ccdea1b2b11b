//! The wall press and traction settings of the center-articulated vehicle as the model file
//! gives them (`[wall_press]`, `[traction]`, docs/model-format.md). Plain data; the physics is in
//! `sizing::traction`, which adds the methods.

/// One leg's spring wall press (seed 001, section 3.3): an arm pivoted at O at the angle α from
/// the pipe axis, a rod from A (L1 along the arm) to a slider at the angle β, the wheel axle at
/// L1 + L2 along the arm, a spring of stiffness k compressed by x pushing the slider
/// (`sizing::traction`'s module docs draw it). Validated by `sizing::traction::WallPress::validate`
/// and, with the file's line and key, by the model file's loader.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WallPress {
    /// k: spring stiffness [N/m].
    pub spring_stiffness_n_per_m: f64,
    /// x: spring compression from its free length at the operating point — the preload the
    /// lead screw sets plus the deflection the pipe imposes [m].
    pub spring_compression_m: f64,
    /// L1 of section 3.3: arm pivot O to the rod joint A [m]. Not the vehicle's L1
    /// (joint to axle); the paper uses the same symbol for both.
    pub pivot_to_rod_joint_m: f64,
    /// L2 of section 3.3: rod joint A to the wheel axle W, along the arm [m].
    pub rod_joint_to_wheel_m: f64,
    /// α: angle of the arm from the pipe axis [rad], 0 < α < π/2.
    pub arm_angle_rad: f64,
    /// β: angle of the rod from the pipe axis [rad], 0 < β < π/2.
    pub rod_angle_rad: f64,
    /// μ of section 3.3's c: friction coefficient of the slider in its guide [1]. Not the
    /// wheel-wall μ of eqs 29-31; the paper uses one symbol for both.
    pub slider_friction_coefficient: f64,
}

/// Which wheels the motors drive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DrivenWheels {
    /// Every wheel of both modules.
    All,
    /// The base module's wheels only.
    Base,
    /// The trailer module's wheels only.
    Trailer,
}

impl DrivenWheels {
    /// All three, in the order the file and the command line list them.
    pub const ALL: [DrivenWheels; 3] = [DrivenWheels::All, DrivenWheels::Base, DrivenWheels::Trailer];

    /// The name in files and on the command line (`all`, `base`, `trailer`).
    pub fn name(self) -> &'static str {
        match self {
            DrivenWheels::All => "all",
            DrivenWheels::Base => "base",
            DrivenWheels::Trailer => "trailer",
        }
    }
}

/// Wheel-wall contact, motion and motors for the traction calculation (`[traction]`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TractionSetup {
    /// μ: static friction coefficient between wheel and pipe wall (eqs 29, 31), ≥ 0 [1].
    pub friction_coefficient: f64,
    /// C_rr: rolling-resistance coefficient (eq 28), 0 ≤ C_rr < 1 [1].
    pub rolling_resistance_coefficient: f64,
    /// a: acceleration along the pipe axis, uphill, ≥ 0 [m/s²].
    pub acceleration_m_s2: f64,
    /// Which wheels drive.
    pub driven: DrivenWheels,
    /// The most torque one wheel motor gives, > 0 [N·m].
    pub max_motor_torque_nm: f64,
    /// How many wheels one motor turns (the wheels of one leg share a shaft, section 5.1), ≥ 1.
    pub wheels_per_motor: u32,
}

impl TractionSetup {
    /// The most torque a driven wheel gets: its motor's, split equally between the wheels it
    /// turns (they sit on one leg, so they press the wall equally and grip alike) [N·m].
    pub fn max_wheel_torque_nm(&self) -> f64 {
        self.max_motor_torque_nm / f64::from(self.wheels_per_motor)
    }
}

/// What designing the wall press needs beyond its geometry (`[press_design]`,
/// docs/model-format.md; `modyn design-press`, [`crate::design::press`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PressDesignSetup {
    /// The pipe diameter at which `[wall_press]`'s angles and compression hold [m].
    pub pipe_diameter_m: f64,
    /// The most normal force one wheel (and its leg) may take [N].
    pub max_normal_force_per_wheel_n: f64,
    /// Lead of the press's lead screw: seat travel per turn [m].
    pub lead_screw_lead_m: f64,
    /// Efficiency of the lead screw, turning torque into seat force, 0 < η ≤ 1 [1].
    pub lead_screw_efficiency: f64,
    /// Torque of the motor that turns the press's lead screw, if known [N·m].
    pub press_motor_torque_nm: Option<f64>,
}

/// The 2-DoF joint's pitch move for sizing its servos (`[joint]`, docs/model-format.md;
/// [`crate::sizing::joint_pitch`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct JointSetup {
    /// Servos that drive the joint together for pitch (section 5.3: two on bevel gears), ≥ 1.
    pub servos: u32,
    /// The swing of one module, from level [deg], 0 < Δ ≤ 180.
    pub pitch_swing_deg: f64,
    /// How long the swing takes [s], > 0.
    pub pitch_move_s: f64,
}
