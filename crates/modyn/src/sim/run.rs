//! A simulation's result, one type for the vehicle and for a serial chain: the sampled state
//! by named column, the energies and the input work at each sample, the integrator's work, and
//! the energy audit ([`EnergyAudit`], shared with inverse dynamics).

use super::integrator::Stats;
use crate::math::energy_audit::EnergyAudit;

/// A finished simulation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Run {
    /// Sample times: every sample spacing from 0, and the end [s].
    pub t_s: Vec<f64>,
    /// The state's columns, each a name with its unit (`phi_b_rad`, `q1_pos_rad`).
    pub columns: Vec<String>,
    /// `columns.len()` values per sample, sample after sample.
    pub values: Vec<f64>,
    /// Kinetic energy T at each sample [J].
    pub kinetic_energy_j: Vec<f64>,
    /// Potential energy V at each sample, if the model has one (a chain under gravity; the
    /// vehicle in its horizontal pipe has none) [J].
    pub potential_energy_j: Option<Vec<f64>>,
    /// Work of the inputs and the damping since t = 0 at each sample [J].
    pub input_work_j: Vec<f64>,
    /// Integrator work.
    pub stats: Stats,
    /// Wall time of the integration [s].
    pub wall_time_s: f64,
    /// The energy balance over the samples.
    pub energy_audit: EnergyAudit,
}

impl Run {
    /// An empty run with these state columns, room for `capacity` samples, with or without a
    /// potential energy.
    pub fn with_columns(columns: Vec<String>, capacity: usize, potential: bool) -> Run {
        Run {
            t_s: Vec::with_capacity(capacity),
            values: Vec::with_capacity(capacity * columns.len()),
            columns,
            kinetic_energy_j: Vec::with_capacity(capacity),
            potential_energy_j: potential.then(|| Vec::with_capacity(capacity)),
            input_work_j: Vec::with_capacity(capacity),
            stats: Stats::default(),
            wall_time_s: 0.0,
            energy_audit: EnergyAudit::from_residual(0.0, 0.0),
        }
    }

    /// Appends a sample (allocates nothing within the capacity).
    pub fn push(&mut self, t_s: f64, state: &[f64], kinetic_j: f64, potential_j: f64, work_j: f64) {
        self.t_s.push(t_s);
        self.values.extend_from_slice(state);
        self.kinetic_energy_j.push(kinetic_j);
        if let Some(v) = &mut self.potential_energy_j {
            v.push(potential_j);
        }
        self.input_work_j.push(work_j);
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True if the run has no sample.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// The state at sample k, in [`Run::columns`] order.
    pub fn row(&self, k: usize) -> &[f64] {
        let n = self.columns.len();
        &self.values[k * n..(k + 1) * n]
    }

    /// Column `name` over the samples (panics on a name the run does not have: a programmer
    /// error).
    pub fn column(&self, name: &str) -> Vec<f64> {
        let c = self.columns.iter().position(|n| n == name).unwrap_or_else(|| panic!("no column {name}"));
        (0..self.len()).map(|k| self.row(k)[c]).collect()
    }

    /// E = T + V at each sample [J].
    pub fn energy_j(&self) -> Vec<f64> {
        match &self.potential_energy_j {
            Some(v) => self.kinetic_energy_j.iter().zip(v).map(|(t, v)| t + v).collect(),
            None => self.kinetic_energy_j.clone(),
        }
    }

    /// Audits the samples against the largest of T(t) and |V(t) − V(0)| (the largest work if
    /// the energy never changes from 0), after the last sample is in.
    pub fn audit(&mut self) {
        let v0 = self.potential_energy_j.as_ref().and_then(|v| v.first().copied()).unwrap_or(0.0);
        let potential = self.potential_energy_j.iter().flatten().map(|v| (v - v0).abs());
        let mut scale = self.kinetic_energy_j.iter().copied().chain(potential).fold(0.0, f64::max);
        if scale == 0.0 {
            scale = self.input_work_j.iter().map(|w| w.abs()).fold(0.0, f64::max);
        }
        self.energy_audit = EnergyAudit::of(&self.energy_j(), &self.input_work_j, scale);
    }

    /// The first sample time with a value that is not finite.
    pub fn first_non_finite(&self) -> Option<f64> {
        (0..self.len()).find(|&k| self.row(k).iter().any(|x| !x.is_finite())).map(|k| self.t_s[k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_audit_measures_energy_less_work_against_the_largest_energy() {
        let mut run = Run::with_columns(vec!["x_m".into()], 3, true);
        run.push(0.0, &[0.0], 0.0, 5.0, 0.0);
        run.push(1.0, &[1.0], 2.0, 4.0, 1.0); // E − E0 − W = 6 − 5 − 1 = 0
        run.push(2.0, &[2.0], 4.0, 3.0, 1.5); // 7 − 5 − 1.5 = 0.5
        run.audit();
        assert_eq!(
            run.energy_audit,
            EnergyAudit { max_abs_residual_j: 0.5, max_relative_residual: 0.125, scale_j: 4.0 }
        );
        assert_eq!(run.column("x_m"), [0.0, 1.0, 2.0]);
        assert_eq!(EnergyAudit::from_residual(0.1, 0.0).max_relative_residual, 1.0);
        assert_eq!(EnergyAudit::from_residual(0.0, 0.0).max_relative_residual, 0.0);
    }
}
