//! Motion of a serial chain along a task: the task's closed-form motion laws ([`laws`]) and
//! the inverse dynamics along them ([`inverse`]): each drive's force, power and work.

pub mod inverse;
pub mod laws;
