//! Numerics that every layer above uses: spatial (6-D) algebra, sine and cosine, quadrature,
//! root finding, unit conversions.

pub mod quadrature;
pub mod roots;
pub mod spatial;
pub mod trig;
pub mod units;
