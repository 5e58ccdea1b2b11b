//! Numerics that every layer above uses: spatial (6-D) algebra, sine and cosine, root finding.

pub mod roots;
pub mod spatial;
pub mod trig;
