//! Exact rational coefficients over `i128`, with an absorbing "overflowed" value instead of a
//! panic.
//!
//! The coefficients the derivation of a chain produces are small: products of ±1, ½ and 2 and
//! sums of a few dozen of them (every constant of the model is a named parameter, never a
//! coefficient). A fixed-width numerator and denominator keep them allocation-free, which is most
//! of the derivation's speed. Should an operation ever leave `i128`, the result becomes
//! [`Rational::OVERFLOW`], which absorbs every later operation like a NaN; the derivation checks
//! for it at the end and returns an error rather than a wrong result.

use std::cmp::Ordering;
use std::fmt;

/// An exact fraction num/den in lowest terms with den > 0, or [`Rational::OVERFLOW`] (den = 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rational {
    num: i128,
    den: i128,
}

/// gcd(|a|, |b|) as i128; `None` only for 2¹²⁷ (both a multiple of i128::MIN, or one MIN and
/// the other 0).
fn gcd(a: i128, b: i128) -> Option<i128> {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).ok()
}

impl Rational {
    /// 0.
    pub const ZERO: Rational = Rational { num: 0, den: 1 };
    /// 1.
    pub const ONE: Rational = Rational { num: 1, den: 1 };
    /// The result of an operation that left `i128`; absorbs all later operations.
    pub const OVERFLOW: Rational = Rational { num: 0, den: 0 };

    /// The integer `n`.
    pub const fn int(n: i64) -> Rational {
        Rational { num: n as i128, den: 1 }
    }

    /// num/den in lowest terms; [`Rational::OVERFLOW`] if `den` is 0 or the reduction overflows.
    pub fn new(num: i128, den: i128) -> Rational {
        if den == 0 {
            return Rational::OVERFLOW;
        }
        let Some(g) = gcd(num, den) else { return Rational::OVERFLOW };
        let (num, den) = (num / g, den / g);
        if den < 0 {
            match (num.checked_neg(), den.checked_neg()) {
                (Some(n), Some(d)) => Rational { num: n, den: d },
                _ => Rational::OVERFLOW,
            }
        } else {
            Rational { num, den }
        }
    }

    /// The numerator (0 for [`Rational::OVERFLOW`]).
    pub fn numer(self) -> i128 {
        self.num
    }

    /// The denominator (> 0; 0 only for [`Rational::OVERFLOW`]).
    pub fn denom(self) -> i128 {
        self.den
    }

    /// Whether this is [`Rational::OVERFLOW`].
    pub fn is_overflow(self) -> bool {
        self.den == 0
    }

    /// Whether this is exactly 0.
    pub fn is_zero(self) -> bool {
        self.num == 0 && self.den != 0
    }

    /// Whether this is an integer (den = 1).
    pub fn is_integer(self) -> bool {
        self.den == 1
    }

    /// The decimal number a finite f64 prints as (its shortest round-trip representation, as a
    /// model file writes it: 0.28 → 7/25, not the binary fraction nearest to it); `None` if `x`
    /// is not finite or that decimal does not fit.
    pub fn from_decimal(x: f64) -> Option<Rational> {
        if !x.is_finite() {
            return None;
        }
        let text = format!("{:e}", x); // d.ddde±k, shortest round trip
        let (mantissa, exp) = text.split_once('e')?;
        let exp: i32 = exp.parse().ok()?;
        let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let digits: i128 = format!("{int}{frac}").parse().ok()?;
        let shift = exp - frac.len() as i32;
        let ten = |k: u32| 10i128.checked_pow(k);
        let r = if shift >= 0 {
            Rational::new(digits.checked_mul(ten(shift as u32)?)?, 1)
        } else {
            Rational::new(digits, ten(shift.unsigned_abs())?)
        };
        (!r.is_overflow()).then_some(r)
    }

    /// The nearest f64 (NaN for [`Rational::OVERFLOW`]).
    pub fn to_f64(self) -> f64 {
        if self.den == 0 { f64::NAN } else { self.num as f64 / self.den as f64 }
    }
}

impl std::ops::Neg for Rational {
    type Output = Rational;

    /// −self.
    fn neg(self) -> Rational {
        match self.num.checked_neg() {
            Some(n) if self.den != 0 => Rational { num: n, den: self.den },
            _ => Rational::OVERFLOW,
        }
    }
}

impl std::ops::Add for Rational {
    type Output = Rational;

    /// self + other.
    fn add(self, other: Rational) -> Rational {
        if self.den == 0 || other.den == 0 {
            return Rational::OVERFLOW;
        }
        // a/b + c/d = (a (d/g) + c (b/g)) / (b/g · d), g = gcd(b, d)
        let Some(g) = gcd(self.den, other.den) else { return Rational::OVERFLOW };
        let sum = (|| {
            let left = self.num.checked_mul(other.den / g)?;
            let right = other.num.checked_mul(self.den / g)?;
            Some((left.checked_add(right)?, (self.den / g).checked_mul(other.den)?))
        })();
        match sum {
            Some((n, d)) => Rational::new(n, d),
            None => Rational::OVERFLOW,
        }
    }
}

impl std::ops::Mul for Rational {
    type Output = Rational;

    /// self · other.
    fn mul(self, other: Rational) -> Rational {
        if self.den == 0 || other.den == 0 {
            return Rational::OVERFLOW;
        }
        // cross-reduce first so that the products stay small
        // (dens are > 0, so both gcds are ≥ 1 and fit)
        let g1 = gcd(self.num, other.den).unwrap_or(1);
        let g2 = gcd(other.num, self.den).unwrap_or(1);
        let product =
            (|| Some(((self.num / g1).checked_mul(other.num / g2)?, (self.den / g2).checked_mul(other.den / g1)?)))();
        match product {
            Some((n, d)) => Rational::new(n, d),
            None => Rational::OVERFLOW,
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Rational) -> Option<Ordering> {
        if self.den == 0 || other.den == 0 {
            return None;
        }
        // compare a/b with c/d through f64 when the cross products would overflow
        match (self.num.checked_mul(other.den), other.num.checked_mul(self.den)) {
            (Some(l), Some(r)) => Some(l.cmp(&r)),
            _ => self.to_f64().partial_cmp(&other.to_f64()),
        }
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.den {
            0 => write!(f, "<overflow>"),
            1 => write!(f, "{}", self.num),
            d => write!(f, "{}/{}", self.num, d),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_exact_and_reduced() {
        let half = Rational::new(1, 2);
        let third = Rational::new(-2, -6);
        assert_eq!(half + third, Rational::new(5, 6));
        assert_eq!(half * Rational::int(2), Rational::ONE);
        assert_eq!(Rational::new(3, -6), Rational::new(-1, 2));
        assert_eq!(half + -half, Rational::ZERO);
        assert!(Rational::new(1, 3) < half);
    }

    #[test]
    fn decimals_read_as_written() {
        assert_eq!(Rational::from_decimal(0.28), Some(Rational::new(7, 25)));
        assert_eq!(Rational::from_decimal(-4.5), Some(Rational::new(-9, 2)));
        assert_eq!(Rational::from_decimal(1200.0), Some(Rational::int(1200)));
        assert_eq!(Rational::from_decimal(0.0), Some(Rational::ZERO));
        assert_eq!(Rational::from_decimal(f64::NAN), None);
        assert_eq!(Rational::from_decimal(1e300), None);
    }

    #[test]
    fn overflow_absorbs_instead_of_panicking() {
        let big = Rational::new(i128::MAX, 1);
        let o = big + Rational::ONE;
        assert!(o.is_overflow());
        assert!((o * Rational::ZERO).is_overflow());
        assert!((big * big).is_overflow());
        assert!((-Rational::new(i128::MIN, 1)).is_overflow());
        assert!(o.to_f64().is_nan());
    }
}
