//! The two papers as printed, each transcribed in one place: what modyn checks and reproduces,
//! never a source of its results.
//!
//! - [`seed000`]: the TRTTR demining arm — eqs 17, 19, 23, section 4's inputs and Table 1;
//! - [`seed001`]: the center-articulated pipe robot — its figures for the vertical pipe.

pub mod seed000;
pub mod seed001;
