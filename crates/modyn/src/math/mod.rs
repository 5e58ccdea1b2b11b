//! Numerics that every layer above uses: spatial (6-D) algebra, sine and cosine.

pub mod spatial;
pub mod trig;
