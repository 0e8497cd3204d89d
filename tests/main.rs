//! The integration tests, one binary: each file of `tests/` is a module
//! of it (`cargo test model::` runs the model's tests, `cargo test
//! catalogue::eq04` one claim's). One binary links the crate once, where a
//! binary per file linked it seventeen times.

mod algebra;
mod book;
mod book_math;
mod catalogue;
mod certificates;
mod cli;
mod coverage;
mod framework;
mod general;
mod modal;
mod model;
mod own_check;
mod planted;
mod response;
mod simulate;
mod snapshots;
