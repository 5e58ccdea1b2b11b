//! `modyn size` and `modyn inverse` integrate one drive's load at the same quadrature nodes with
//! the same RMS (issue 15): on every shipped task, a direct drive's RMS torque is the run's RMS
//! force to the bit, and a lossless gearbox of ratio i divides it by i (to rounding).

use modyn::input::builtin::{TASKS, chain, task};
use modyn::math::sampling::DEFAULT_SAMPLE_DT_S;
use modyn::model::ChainModel;
use modyn::model::drive::Drive;
use modyn::motion::inverse::inverse;
use modyn::sizing::chain::drives_along;
use modyn::sizing::selection::Limits;

#[test]
fn size_and_inverse_agree_on_every_shipped_task() {
    let catalogue = modyn::input::builtin::catalogue();
    for (path, model_file, _) in TASKS {
        let mut c = chain(model_file).expect("a shipped chain");
        let t = task(path, &c).expect("a shipped task");
        let model = ChainModel::compile(&c);
        let run = inverse(&model, &t, DEFAULT_SAMPLE_DT_S).unwrap();
        for (drive, scale) in [(Drive::Direct, 1.0), (Drive::Gearbox { ratio: 4.0, efficiency: 1.0 }, 0.25)] {
            for m in &mut c.modules {
                m.drive = Some(drive);
            }
            // the drives do not enter the dynamics: the same run, the model recompiled with them
            let drives = drives_along(&ChainModel::compile(&c), &run, &catalogue, &Limits::default()).unwrap();
            assert_eq!(drives.len(), c.dof(), "{path}");
            for (d, m) in drives.iter().zip(&run.modules) {
                let (size, inverse) = (d.duty.rms_torque_nm, scale * m.summary.rms_force);
                if scale == 1.0 {
                    assert_eq!(size.to_bits(), inverse.to_bits(), "{path} `{}`: {size} vs {inverse}", m.name);
                } else {
                    // one rounding of the ratio per node: ~1e-16 relative, 4e-15 allows the sum's
                    assert!((size - inverse).abs() <= 4e-15 * inverse, "{path} `{}`: {size} vs {inverse}", m.name);
                }
                assert!(d.duty.peak_torque_nm >= d.duty.rms_torque_nm, "{path} `{}`", m.name);
            }
        }
    }
}
