//! `copzmp`: the command-line front of the copzmp library. Argument parsing, progress and
//! printing only; every computation is in the library.
//!
//! Exit codes: 0 success; 2 bad input or usage (the message names the file, line, column or key);
//! killed by SIGINT or SIGTERM (status 130, 143) when interrupted, after removing its temporary
//! files (see `signals`).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod analyze;
mod c3d;
mod mcap;
mod signals;
mod support;
mod zmp;

/// CoP, ZMP and their agreement for walking robots and people (Sardain & Bessonnet, 2004).
#[derive(Parser)]
#[command(name = "copzmp", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Analyse a trial: CoP, ZMP, their agreement, margins, plots and a report.
    Analyze(analyze::Args),
    /// Model ZMP of a URDF robot or a segment model from a motion file.
    Zmp(zmp::Args),
    /// Force plates of a C3D file: per-plate and combined CoP.
    C3d(c3d::Args),
    /// Support polygon and ZMP support area of a stance.
    Support(support::Args),
    /// ROS 2 bags (MCAP): topics, types, message counts, rates, time span.
    Mcap(mcap::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(e) = signals::install() {
        eprintln!("warning: cannot handle SIGINT/SIGTERM ({e}): an interrupted run may leave temporary files");
    }
    let result = match cli.command {
        Command::Analyze(args) => analyze::run(args),
        Command::Zmp(args) => zmp::run(args),
        Command::C3d(args) => c3d::run(args),
        Command::Support(args) => support::run(args),
        Command::Mcap(args) => mcap::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
