//! Simulate seed 001's pipe-inspection robot in case 2 (a constant wheel torque for 20 s) and
//! print where it ends and how well energy balances.
//!
//!     cargo run --release --example pipe_robot

use modyn::input::builtin;
use modyn::sim::vehicle::simulate;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let robot = builtin::articulated_inspection();
    let case2 = builtin::case(2, &robot);
    let run = simulate(&robot, &case2, Some(0.5))?;
    let last = run.len() - 1;
    for name in ["x_m", "y_m", "theta_rad"] {
        println!("{name} at {} s: {:.4}", run.t_s[last], run.column(name)[last]);
    }
    println!(
        "{} right-hand-side evaluations; energy audit: max |E - E(0) - W| = {:.2e} J ({:.1e} of max E)",
        run.stats.rhs_evaluations, run.energy_audit.max_abs_residual_j, run.energy_audit.max_relative_residual
    );
    Ok(())
}
