//! `copzmp mcap`: what a ROS 2 bag holds. Thin: reading is `copzmp::io::mcap`.

use std::path::PathBuf;

use anyhow::Context;
use copzmp::io::mcap::{info, BagInfo};

/// Arguments of `copzmp mcap`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  copzmp mcap --info run.mcap      topics, message types, counts, rates and time span
  copzmp zmp --model robot.urdf --motion run.mcap --joint-states /joint_states --base-pose /odom -o zmp.csv

Bags are read as docs/formats.md, \"ROS 2 bags (MCAP)\" describes.")]
pub struct Args {
    /// The MCAP file.
    file: PathBuf,
    /// Print the topics: type, message count, mean rate, time span (the only mode for now).
    #[arg(long)]
    info: bool,
}

/// Runs `copzmp mcap`.
pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.info,
        "copzmp mcap: give --info (the bag's data is read by `copzmp zmp --motion FILE.mcap` and trial files)"
    );
    let bag = info(&args.file).context("reading the MCAP file")?;
    print!("{}", format_info(&bag));
    Ok(())
}

fn format_info(bag: &BagInfo) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let (a, b) = bag.log_time_ns;
    let span = b.saturating_sub(a) as f64 / 1e9;
    let messages: u64 = bag.topics.iter().map(|t| t.messages).sum();
    let _ = writeln!(
        s,
        "{}: {} topics, {messages} messages, {span:.3} s (log time {a} .. {b} ns)",
        bag.file,
        bag.topics.len()
    );
    let width = bag
        .topics
        .iter()
        .map(|t| t.topic.len())
        .max()
        .unwrap_or(5)
        .max(5);
    let twidth = bag
        .topics
        .iter()
        .map(|t| t.message_type.len())
        .max()
        .unwrap_or(4)
        .max(4);
    let _ = writeln!(
        s,
        "  {:<width$}  {:<twidth$}  {:>9}  {:>10}  {:>9}",
        "topic", "type", "messages", "rate (Hz)", "span (s)"
    );
    for t in &bag.topics {
        let rate = t.rate_hz().map_or("-".to_owned(), |r| format!("{r:.2}"));
        let span = t.log_time_ns.1.saturating_sub(t.log_time_ns.0) as f64 / 1e9;
        let ty = if t.message_type.is_empty() {
            "(no schema)"
        } else {
            &t.message_type
        };
        let _ = writeln!(
            s,
            "  {:<width$}  {ty:<twidth$}  {:>9}  {rate:>10}  {span:>9.3}",
            t.topic, t.messages
        );
    }
    s
}
