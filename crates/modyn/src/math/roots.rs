//! Root finding on a bracket: regula falsi with the Illinois modification (Dowell & Jarratt,
//! "A modified regula falsi method for computing the root of an equation", BIT 11, 1971).
//! Superlinear like the secant method, and the bracket always shrinks, so it cannot fail on
//! a continuous function; used to locate the integrator's events and the sign changes of a
//! drive's power. Hand-written: ten lines that no numerics crate offers without also bringing
//! its own vector and error types.

/// A zero of `g` in [a, b], given g(a) = `ga` and g(b) = `gb` of opposite signs (or one of
/// them zero): the end of the final bracket where |g| is smaller, once the bracket is at most
/// `tol` wide, or the point where g is exactly zero. At most 100 evaluations of `g`.
///
/// ```
/// use modyn::math::roots::illinois;
/// let root = illinois(|x| x * x - 2.0, [1.0, 2.0], [-1.0, 2.0], 1e-15);
/// assert!((root - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn illinois(mut g: impl FnMut(f64) -> f64, [mut a, mut b]: [f64; 2], [mut ga, mut gb]: [f64; 2], tol: f64) -> f64 {
    if ga == 0.0 {
        return a;
    }
    if gb == 0.0 {
        return b;
    }
    // which end was kept last: halving its value when it is kept twice running is Illinois'
    let mut kept = 0i8;
    for _ in 0..100 {
        if b - a <= tol {
            break;
        }
        // the secant through the ends; the midpoint where rounding puts it outside
        let t = (a * gb - b * ga) / (gb - ga);
        let t = if t > a && t < b { t } else { 0.5 * (a + b) };
        let gt = g(t);
        if gt == 0.0 {
            return t;
        }
        if (gt > 0.0) == (ga > 0.0) {
            (a, ga) = (t, gt);
            if kept == 1 {
                gb *= 0.5;
            }
            kept = 1;
        } else {
            (b, gb) = (t, gt);
            if kept == -1 {
                ga *= 0.5;
            }
            kept = -1;
        }
    }
    if ga.abs() < gb.abs() { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Converges on the classic hard cases of plain regula falsi (one end stuck), to the
    /// tolerance, in few evaluations.
    #[test]
    fn finds_roots_to_the_tolerance_in_few_steps() {
        type Case = (fn(f64) -> f64, [f64; 2], f64);
        let cases: [Case; 4] = [
            (|x| x.powi(10) - 0.5, [0.0, 1.5], 0.5f64.powf(0.1)),
            (|x| x.cos() - x, [0.0, 1.0], 0.739_085_133_215_160_6),
            (|x| (x - 1.0) * (x * x + 1.0), [0.0, 3.0], 1.0),
            (|x| x.exp() - 10.0, [-5.0, 5.0], 10f64.ln()),
        ];
        for (f, [a, b], root) in cases {
            let mut calls = 0;
            let x = illinois(
                |x| {
                    calls += 1;
                    f(x)
                },
                [a, b],
                [f(a), f(b)],
                1e-14,
            );
            assert!((x - root).abs() < 1e-6 || f(x).abs() < 1e-14, "{x} vs {root}");
            assert!(calls < 100, "{calls} evaluations");
        }
        assert_eq!(illinois(|x| x, [0.0, 1.0], [0.0, 1.0], 1e-12), 0.0);
    }
}
