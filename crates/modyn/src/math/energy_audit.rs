//! The energy balance of a run — E(t) − E(0) − W(t) against a scale — one type for the
//! simulators (`sim::run`) and for inverse dynamics along a task (`motion::inverse`).

/// The energy balance of a run: E(t) − E(0) − W(t), which vanishes along an exact solution (E the
/// mechanical energy, W the work of the inputs and the damping since t = 0).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EnergyAudit {
    /// max_t |E(t) − E(0) − W(t)| [J].
    pub max_abs_residual_j: f64,
    /// The same divided by `scale_j`; 1 if the scale is 0 and the residual is not [-].
    pub max_relative_residual: f64,
    /// What the residual is measured against: the largest energy of the run, or the work
    /// the drives put in [J].
    pub scale_j: f64,
}

impl EnergyAudit {
    /// The audit of a run with energy `energy_j[k]` and input work `work_j[k]` at each sample,
    /// against `scale_j`.
    pub fn of(energy_j: &[f64], work_j: &[f64], scale_j: f64) -> EnergyAudit {
        let e0 = energy_j.first().copied().unwrap_or(0.0);
        let residual = energy_j.iter().zip(work_j).map(|(e, w)| (e - e0 - w).abs()).fold(0.0, f64::max);
        EnergyAudit::from_residual(residual, scale_j)
    }

    /// The audit with a residual found elsewhere (inverse dynamics measures it at its own nodes).
    pub fn from_residual(max_abs_residual_j: f64, scale_j: f64) -> EnergyAudit {
        let max_relative_residual = if scale_j > 0.0 {
            max_abs_residual_j / scale_j
        } else if max_abs_residual_j > 0.0 {
            1.0
        } else {
            0.0
        };
        EnergyAudit { max_abs_residual_j, max_relative_residual, scale_j }
    }
}
