//! One module per subcommand: its clap arguments and a `run` function.
//! A new subcommand is a new module here and one variant of `Command` in
//! `main.rs`.
pub mod analyze;
pub mod batch;
pub mod estimate;
pub mod friction_curves;
pub mod land;
