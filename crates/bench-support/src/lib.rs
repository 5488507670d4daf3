//! What the benchmarks share, and the tests that check what a benchmark
//! times: medians over repeated runs ([`timing`]), the benches' Python
//! ([`python`]) and controller instances through the FMI C ABI
//! ([`controllers`]).

pub mod controllers;
pub mod python;
pub mod timing;
