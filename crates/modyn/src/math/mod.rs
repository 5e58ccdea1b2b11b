//! Numerics that every layer above uses: spatial (6-D) algebra, sine and cosine, quadrature,
//! root finding, unit conversions, sample grids over time and the energy audit of a run.

pub mod energy_audit;
pub mod quadrature;
pub mod roots;
pub mod sampling;
pub mod spatial;
pub mod trig;
pub mod units;
