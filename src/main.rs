//! The `rins-explorer` command: the desktop app with no arguments, `simulate` headless.

use clap::{Parser, Subcommand};
use rins_explorer::engine::simulation::{simulate_with, PropagationOptions};
use rins_explorer::report::{write_csv, write_json, write_summary};
use rins_explorer::scenario::Scenario;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Explore how gyro mounting errors couple with rotation and Earth rate in a rotating INS.
#[derive(Parser)]
#[command(version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario file headless and report the accumulations and navigation errors.
    Simulate {
        /// The scenario (TOML, see docs/scenario-format.md).
        file: PathBuf,
        /// Print the JSON object of docs/scenario-format.md on standard output.
        #[arg(long)]
        json: bool,
        /// Write the time series (t, eps^n, accumulated angle, phi, dv, position error) as CSV.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Number of samples in the CSV time series.
        #[arg(long, default_value_t = 2000, value_parser = clap::value_parser!(u32).range(2..=1_000_000))]
        samples: u32,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        None => open_app(),
        Some(Command::Simulate {
            file,
            json,
            csv,
            samples,
        }) => run_simulate(&file, json, csv.as_deref(), samples as usize),
    }
}

#[cfg(feature = "gui")]
fn open_app() -> ExitCode {
    match rins_explorer::gui::run_native() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rins-explorer: cannot open the window: {e}");
            eprintln!("The command line still works: rins-explorer simulate FILE --json");
            ExitCode::FAILURE
        }
    }
}

#[cfg(not(feature = "gui"))]
fn open_app() -> ExitCode {
    use clap::CommandFactory;
    let _ = Cli::command().print_help();
    ExitCode::SUCCESS
}

fn run_simulate(
    file: &std::path::Path,
    json: bool,
    csv: Option<&std::path::Path>,
    samples: usize,
) -> ExitCode {
    let scenario = match Scenario::from_file(file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let input = match scenario.to_input() {
        Ok(i) => i,
        Err(e) => {
            eprintln!("error: {}: {e}", file.display());
            return ExitCode::from(2);
        }
    };
    // A CSV is read as a table on an even time grid: sample exactly there.
    let options = PropagationOptions {
        exact_sample_times: csv.is_some(),
        ..Default::default()
    };
    let output = simulate_with(&input, samples, options);
    if let Some(path) = csv {
        let written = std::fs::File::create(path).and_then(|f| {
            let mut w = std::io::BufWriter::new(f);
            write_csv(&mut w, &input, &output)?;
            w.flush()
        });
        if let Err(e) = written {
            eprintln!("error: {}: cannot write the CSV: {e}", path.display());
            return ExitCode::FAILURE;
        }
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let printed = if json {
        write_json(&mut out, &scenario.name, &output)
    } else {
        write_summary(&mut out, &scenario.name, &output)
    };
    match printed.and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        // A closed pipe (`| head`) is not an error worth a message.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: cannot write the output: {e}");
            ExitCode::FAILURE
        }
    }
}
