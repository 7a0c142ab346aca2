//! `runway-mu`: simulate a landing, record its FDR, estimate runway friction.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod cmd;

#[derive(Parser, Debug)]
#[command(
    name = "runway-mu",
    version,
    about = "Tyre-runway friction from flight-data-recorder data: simulated landings and the estimator",
    long_about = "Simulates the thesis's landing (Curry 2013) with a six-degree-of-freedom truth model, \
records it with a 14 CFR 121 Appendix M flight-data recorder, runs the friction estimator on the \
recorder frames and reports the true and estimated aircraft-level friction coefficients. \
All outputs are SI; column names carry their units."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Simulate one landing, record it, estimate friction, write the results.
    Land(Box<cmd::land::LandArgs>),
    /// Estimate runway friction from a real recorder export and print a runway condition report.
    Estimate(Box<cmd::estimate::EstimateArgs>),
    /// Print the tyre model's braking-COF summary per surface and slip
    /// (the thesis's Figures 7-12 test).
    FrictionCurves(cmd::friction_curves::Args),
    /// Many landings of one scenario over all cores (seeds derived from --seed and the run
    /// index; identical results whatever --jobs), one summary row per run.
    Batch(cmd::batch::Args),
    /// The thesis's analyses: estimation, rate-sweep, sensitivity, monte-carlo, report (tables, plots, JSON).
    Analyze(cmd::analyze::Args),
}

fn main() -> ExitCode {
    // Argument errors exit 1 like every other error (help and version 0).
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            };
            e.print().ok();
            return code;
        }
    };
    let r = match cli.command {
        Command::Land(a) => cmd::land::run(*a),
        Command::FrictionCurves(a) => cmd::friction_curves::run(a),
        Command::Estimate(a) => cmd::estimate::run(*a),
        Command::Batch(a) => cmd::batch::run(a),
        Command::Analyze(a) => cmd::analyze::run(a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("runway-mu: error: {e}");
            ExitCode::FAILURE
        }
    }
}
