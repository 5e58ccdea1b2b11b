//! Quadrature over time: the rules modyn integrates with, and the one way an integral and a
//! root-mean-square are formed from a rule's nodes — so that the figures `modyn inverse` and
//! `modyn size` report for one drive come from the same sums.
//!
//! The rules: Gauss–Lobatto with 6 points (exact for polynomials of degree 9, both ends nodes:
//! the inverse dynamics along a task's closed-form pieces) and Gauss–Legendre with 2 points
//! (exact for degree 3: squares and products of linear interpolants of samples). Abramowitz &
//! Stegun, *Handbook of Mathematical Functions* (1964), 25.4.29 and 25.4.32.

/// One node of a quadrature rule over time: ∫ f dt ≈ Σ `weight_s` · f(`t_s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// Where f is evaluated [s].
    pub t_s: f64,
    /// Its weight [s].
    pub weight_s: f64,
}

/// 6-point Gauss–Lobatto nodes on [−1, 1] and weights (ends included).
const LOBATTO_NODES: [f64; 6] = [
    -1.0,
    -0.765_055_323_929_464_7, // −√(1/3 + 2√7/21)
    -0.285_231_516_480_645_1, // −√(1/3 − 2√7/21)
    0.285_231_516_480_645_1,
    0.765_055_323_929_464_7,
    1.0,
];
const LOBATTO_WEIGHTS: [f64; 6] = [
    1.0 / 15.0,
    0.378_474_956_297_847,   // (14 − √7)/30
    0.554_858_377_035_486_4, // (14 + √7)/30
    0.554_858_377_035_486_4,
    0.378_474_956_297_847,
    1.0 / 15.0,
];

/// 2-point Gauss–Legendre node on [−1, 1]: ±1/√3, weights 1.
const GAUSS_NODE: f64 = 0.577_350_269_189_625_8;

/// The 6-point Gauss–Lobatto rule on [a, b]; its first and last nodes are a and b exactly.
pub fn lobatto6(a: f64, b: f64) -> [Node; 6] {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    std::array::from_fn(|j| Node {
        t_s: match j {
            0 => a,
            5 => b,
            _ => mid + half * LOBATTO_NODES[j],
        },
        weight_s: LOBATTO_WEIGHTS[j] * half,
    })
}

/// The 2-point Gauss–Legendre rule on [a, b].
pub fn gauss2(a: f64, b: f64) -> [Node; 2] {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    [Node { t_s: mid - half * GAUSS_NODE, weight_s: half }, Node { t_s: mid + half * GAUSS_NODE, weight_s: half }]
}

/// Σ w f over (weight, value) pairs: the integral the rule gives.
pub fn integral(terms: impl Iterator<Item = (f64, f64)>) -> f64 {
    terms.map(|(w, f)| w * f).sum()
}

/// √(∫ f² dt / `duration_s`) over (weight, value) pairs: the root-mean-square over a cycle of
/// that length (0 for a cycle of no length).
///
/// ```
/// use modyn::math::quadrature::{lobatto6, root_mean_square};
/// // sin t over a period: RMS 1/√2 (degree-9 exactness on pieces of π/8 gives ~1e-12)
/// let pieces = (0..16).flat_map(|k| lobatto6(k as f64 * std::f64::consts::PI / 8.0, (k + 1) as f64 * std::f64::consts::PI / 8.0));
/// let rms = root_mean_square(pieces.map(|n| (n.weight_s, n.t_s.sin())), 2.0 * std::f64::consts::PI);
/// assert!((rms - 0.5f64.sqrt()).abs() < 1e-12);
/// ```
pub fn root_mean_square(terms: impl Iterator<Item = (f64, f64)>, duration_s: f64) -> f64 {
    if duration_s > 0.0 { (integral(terms.map(|(w, f)| (w, f * f))) / duration_s).sqrt() } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lobatto_is_exact_to_degree_nine_and_gauss_to_three() {
        for degree in 0..=11 {
            let exact = (2f64.powi(degree + 1) - (-1f64).powi(degree + 1)) / f64::from(degree + 1);
            let lobatto = integral(lobatto6(-1.0, 2.0).iter().map(|n| (n.weight_s, n.t_s.powi(degree))));
            let gauss = integral(gauss2(-1.0, 2.0).iter().map(|n| (n.weight_s, n.t_s.powi(degree))));
            let (lobatto_ok, gauss_ok) = (
                (lobatto - exact).abs() < 1e-12 * exact.abs().max(1.0),
                (gauss - exact).abs() < 1e-13 * exact.abs().max(1.0),
            );
            assert_eq!(lobatto_ok, degree <= 9, "Lobatto, degree {degree}: {lobatto} vs {exact}");
            assert_eq!(gauss_ok, degree <= 3, "Gauss, degree {degree}: {gauss} vs {exact}");
        }
        assert_eq!((lobatto6(0.3, 0.7)[0].t_s, lobatto6(0.3, 0.7)[5].t_s), (0.3, 0.7));
    }
}
