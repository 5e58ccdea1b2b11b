//! Size the drives of seed 000's TRTTR arm along its shipped task: inverse dynamics, then each
//! drive's duty cycle against the motor catalogue, and what (if anything) does not fit.
//!
//!     cargo run --release --example size_a_drive

use modyn::input::builtin;
use modyn::model::ChainModel;
use modyn::motion::inverse::inverse;
use modyn::sizing::chain::size_chain;
use modyn::sizing::selection::Limits;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = builtin::trttr_demining();
    let (path, _, text) = builtin::TASKS.iter().find(|(p, _, _)| p.ends_with("trttr-demining.toml")).expect("shipped");
    let task = modyn::input::task::parse(&modyn::input::SourceFile::from_text(*path, *text), &arm)?;
    let model = ChainModel::compile(&arm); // one compiled model for the dynamics and the sizing
    let run = inverse(&model, &task, 0.01)?;
    let catalogue = builtin::catalogue();
    let sizing = size_chain(&model, Some(&run), &catalogue, &Limits::default())?;
    for drive in &sizing.along_task {
        let motor = drive.selection.best().map_or("none fits".to_string(), |c| c.motor.name.clone());
        println!(
            "{} ({}): RMS {:.3} N·m, peak {:.3} N·m at the motor -> {motor}",
            drive.module, drive.drive, drive.duty.rms_torque_nm, drive.duty.peak_torque_nm
        );
    }
    let shortfalls = sizing.shortfalls();
    println!("{}", if shortfalls.is_empty() { "everything fits".to_string() } else { shortfalls.join("\n") });
    Ok(())
}
