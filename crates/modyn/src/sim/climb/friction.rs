//! The wheel-wall friction law of the climb: a regularised Coulomb law μ(s) in the slip velocity
//! s = ω r − v, of Pacejka's "magic formula" shape (Pacejka & Bakker, SAE 920002, 1992),
//!
//! ```text
//!     μ(s) = μ_p sin(C atan(s / v_ε)),   C = 2 − (2/π) asin(μ_k / μ_p)   (0 < μ_k ≤ μ_p)
//! ```
//!
//! odd and smooth in s: it rises from 0 with slope μ_p C / v_ε, reaches the peak μ_p
//! (`friction_peak`) at s* = v_ε tan(π / (2C)), and falls monotonically toward the sliding
//! value μ_k (`friction_sliding`) as |s| → ∞. v_ε is the regularisation velocity
//! (`regularisation_velocity_m_s`): the slip below which the contact behaves like a stiff
//! viscous one instead of switching between stick and slip. With μ_k = μ_p (C = 1) the curve
//! rises monotonically to μ_p and has no finite peak.
//!
//! Why regularised rather than exact stick–slip switching: the robot has up to four wheel groups,
//! each of which may stick or slip, and a sampled controller; a switching model needs an event
//! per transition and a consistent choice of which contacts stick (a linear complementarity
//! problem at every switch). The regularised law keeps the ODE smooth, its dissipation μ N s is
//! ≥ 0 everywhere (μ(s) s ≥ 0), and its stiffness (≈ μ_p C N / v_ε) is what the linearly
//! implicit integrator (`sim::integrator::rosenbrock`) is for. The price: under a steady load
//! F < μ_p N the contact creeps at a small slip s with μ(s) N = F instead of sticking, of order
//! v_ε: at the shipped scenarios' v_ε = 0.2 mm/s and F / N = 0.33, s = 0.11 mm/s, 0.1 % of the
//! climbing speed.

use std::f64::consts::{FRAC_PI_2, PI};

/// A slip curve μ(s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SlipCurve {
    /// μ_p: the peak friction coefficient [1].
    pub peak: f64,
    /// μ_k: the coefficient at large slip [1], 0 < μ_k ≤ μ_p.
    pub sliding: f64,
    /// v_ε: the regularisation velocity [m/s] > 0.
    pub regularisation_velocity_m_s: f64,
    /// C of the formula (module docs), in [1, 2).
    shape: f64,
}

impl SlipCurve {
    /// The curve with peak μ_p, sliding value μ_k and regularisation velocity v_ε (checked by
    /// the scenario loader: 0 < μ_k ≤ μ_p, v_ε > 0).
    pub fn new(peak: f64, sliding: f64, regularisation_velocity_m_s: f64) -> SlipCurve {
        let shape = 2.0 - 2.0 / PI * (sliding / peak).min(1.0).asin();
        SlipCurve { peak, sliding, regularisation_velocity_m_s, shape }
    }

    /// μ(s) at slip velocity `slip_m_s` [1].
    #[inline]
    pub fn mu(&self, slip_m_s: f64) -> f64 {
        self.peak * (self.shape * (slip_m_s / self.regularisation_velocity_m_s).atan()).sin()
    }

    /// μ(s) and its slope dμ/ds = μ_p C cos(C atan(s/v_ε)) / (v_ε (1 + (s/v_ε)²)) [1, s/m].
    #[inline]
    pub fn mu_and_slope(&self, slip_m_s: f64) -> (f64, f64) {
        let q = slip_m_s / self.regularisation_velocity_m_s;
        let (sin, cos) = (self.shape * q.atan()).sin_cos();
        (self.peak * sin, self.peak * self.shape * cos / (self.regularisation_velocity_m_s * (1.0 + q * q)))
    }

    /// The slip velocity at the peak, s* = v_ε tan(π / (2C)) [m/s]; infinite when μ_k = μ_p.
    pub fn peak_slip_m_s(&self) -> f64 {
        if self.shape <= 1.0 {
            f64::INFINITY
        } else {
            self.regularisation_velocity_m_s * (FRAC_PI_2 / self.shape).tan()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_curve_peaks_at_friction_peak_and_decays_to_friction_sliding() {
        let c = SlipCurve::new(0.5, 0.4, 1e-3);
        let s_star = c.peak_slip_m_s();
        assert!((c.mu(s_star) - 0.5).abs() < 1e-15);
        assert!(c.mu(s_star * 0.99) < 0.5 && c.mu(s_star * 1.01) < 0.5);
        assert!((c.mu(1e6) - 0.4).abs() < 1e-6, "{}", c.mu(1e6));
        // odd, dissipative, monotone beyond the peak
        for s in [1e-6, 1e-4, 3e-3, 0.1, 10.0] {
            assert_eq!(c.mu(-s), -c.mu(s));
            assert!(c.mu(s) * s > 0.0);
        }
        let tail: Vec<f64> = (1..50).map(|k| c.mu(s_star * (1.0 + k as f64))).collect();
        assert!(tail.windows(2).all(|w| w[1] < w[0]));
        assert_eq!(c.mu(0.0), 0.0);
        // the slope against a central difference
        for s in [-3e-3, 0.0, 2e-4, 1.3e-3, 0.05] {
            let (mu, slope) = c.mu_and_slope(s);
            let h = 1e-9;
            let fd = (c.mu(s + h) - c.mu(s - h)) / (2.0 * h);
            assert_eq!(mu, c.mu(s));
            assert!((slope - fd).abs() < 1e-6 * slope.abs().max(1.0), "{s}: {slope} vs {fd}");
        }
        // equal peak and sliding: monotone to the peak
        let flat = SlipCurve::new(0.5, 0.5, 1e-3);
        assert!(flat.peak_slip_m_s().is_infinite());
        assert!((flat.mu(1e9) - 0.5).abs() < 1e-9 && flat.mu(1.0) < 0.5);
    }
}
