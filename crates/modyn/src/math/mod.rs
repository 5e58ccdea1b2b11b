//! Numerics that every layer above uses: spatial (6-D) algebra, sine and cosine, quadrature,
//! root finding.

pub mod quadrature;
pub mod roots;
pub mod spatial;
pub mod trig;
