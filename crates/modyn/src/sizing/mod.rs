//! Drive sizing: what force, torque, speed and power each drive must deliver, and which real
//! motor does it.
//!
//! - seed 000: the ball-screw base translation module (MTB SIL, eqs 24-32, Table 1);
//! - seed 001: wheel traction and the spring wall press in inclined pipes (section 3.3, eqs 28-32);
//! - both: a motor catalogue, transmissions, duty-cycle figures (peak, RMS, speed, inertia ratio)
//!   and motor selection with margins.
//!
//! Everything here is SI (N, m, s, rad, W); conventional units (rpm, kW·min/rot, kg·cm) appear
//! only in names that say so.

pub mod ball_screw;
pub mod catalogue;
pub mod chain;
pub mod duty;
pub mod joint_pitch;
pub mod selection;
pub mod traction;
pub mod transmission;
pub mod wheel_motor;
