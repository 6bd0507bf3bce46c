//! The `rins-explorer` command: the desktop app with no arguments; `simulate`, `compare` and
//! `budget` headless (`docs/scenario-format.md` fixes their outputs).

use clap::{Parser, Subcommand};
use rins_explorer::design::budget::budget;
use rins_explorer::design::compare::compare;
use rins_explorer::design::sensitivity::{sensitivity_matrix, UnitSizes};
use rins_explorer::design::SchemeChoice;
use rins_explorer::engine::simulation::{simulate_streaming, PropagationOptions};
use rins_explorer::engine::strapdown::simulate_exact;
use rins_explorer::report::design::{
    budget_json, compare_json, monte_carlo_json, write_budget_csv, write_compare_csv, write_value,
};
use rins_explorer::report::{
    run_and_write_json_with_final, write_csv_samples, write_summary, FirstPeriod,
};
use rins_explorer::scenario::{FieldError, Scenario};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Explore how the sensor errors of a rotating INS (bias, scale factor, mounting) couple with the
/// rotation and the Earth's rate, and which rotation schemes cancel them.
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
        /// Run the exact nonlinear strapdown of the same IMU and errors for the navigation error
        /// (`final`, the summary and the CSV); the periods and closed form stay the linear model's.
        #[arg(long)]
        exact: bool,
        /// Update rate of the exact strapdown, Hz.
        #[arg(long, value_name = "HZ", default_value_t = rins_explorer::engine::strapdown::DEFAULT_UPDATE_RATE_HZ, requires = "exact")]
        rate_hz: f64,
    },
    /// The file's IMU under several schemes, ranked by the run-length position error.
    Compare {
        /// The scenario (TOML, see docs/scenario-format.md).
        file: PathBuf,
        /// Schemes to compare, comma-separated: presets (static, continuous, reversing,
        /// four-position, dual-axis-8, dual-axis-16) and `file` (the file's own scheme).
        /// Default: every preset, and `file` when the file's scheme is custom.
        #[arg(long, value_delimiter = ',')]
        schemes: Option<Vec<String>>,
        /// Print the JSON object on standard output.
        #[arg(long)]
        json: bool,
        /// Write the ranked table as CSV.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
    },
    /// The error budget under the file's sigmas and the sensitivity matrix of every error term.
    Budget {
        /// The scenario (TOML, see docs/scenario-format.md).
        file: PathBuf,
        /// Print the JSON object on standard output.
        #[arg(long)]
        json: bool,
        /// Write the per-term table and the sensitivity matrix as CSV.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Also run N Monte Carlo draws through the full engine, a check of the analytic sigma.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(2..=1_000_000))]
        monte_carlo: Option<u32>,
        /// Seed of the Monte Carlo draws (by default the app's, which then draws the same).
        #[arg(long, default_value_t = rins_explorer::design::monte_carlo::DEFAULT_SEED)]
        seed: u64,
    },
    /// Search rotation schemes for the smallest budget (largest rms position error over the run).
    Optimise(OptimiseArgs),
    /// Print a scenario with the custom steps of a PSINS turntable table (`rotparas` rows).
    ImportPsins {
        /// The table: rows `k Ubx Uby Ubz angle_deg T [T0 [T1]]`.
        file: PathBuf,
    },
    /// Print the scheme of a scenario file as PSINS turntable rows.
    ExportPsins {
        /// The scenario (TOML, see docs/scenario-format.md).
        file: PathBuf,
    },
}

/// `optimise`'s flags (docs/scenario-format.md).
#[derive(clap::Args)]
struct OptimiseArgs {
    /// The scenario (TOML, see docs/scenario-format.md).
    file: PathBuf,
    /// Print the JSON object on standard output.
    #[arg(long)]
    json: bool,
    /// The largest excursion of the outer and the inner gimbal from its start, deg, or `none`
    /// (a slip ring): e.g. `360,none`.
    #[arg(long, value_name = "OUTER,INNER")]
    max_excursion_deg: Option<String>,
    /// The fastest turn, deg/s (default: the file's rate_deg_s).
    #[arg(long, value_name = "DEG_S")]
    max_rate_deg_s: Option<f64>,
    /// The longest period, s.
    #[arg(long, value_name = "S")]
    max_period_s: Option<f64>,
    /// The most turn steps an hour.
    #[arg(long, value_name = "N")]
    max_turns_per_h: Option<f64>,
    /// Seed of the search's draws.
    #[arg(long, default_value_t = rins_explorer::design::optimise::DEFAULT_SEED)]
    seed: u64,
    /// Stop the search after this much wall time, s.
    #[arg(long, default_value_t = rins_explorer::design::optimise::DEFAULT_MAX_SECONDS)]
    max_seconds: f64,
    /// Stop the search after this many budget evaluations (with a time cap not reached, the
    /// same seed and cap give the same result).
    #[arg(long, default_value_t = rins_explorer::design::optimise::DEFAULT_MAX_EVALUATIONS)]
    max_evaluations: usize,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => return open_app(),
        Some(Command::Simulate {
            file,
            json,
            csv,
            samples,
            exact,
            rate_hz,
        }) => {
            let exact = exact.then_some(rate_hz);
            run_simulate(&file, json, csv.as_deref(), samples as usize, exact)
        }
        Some(Command::Compare {
            file,
            schemes,
            json,
            csv,
        }) => run_compare(&file, schemes.as_deref(), json, csv.as_deref()),
        Some(Command::Budget {
            file,
            json,
            csv,
            monte_carlo,
            seed,
        }) => run_budget(
            &file,
            json,
            csv.as_deref(),
            monte_carlo.map(|n| (n as usize, seed)),
        ),
        Some(Command::Optimise(args)) => run_optimise(&args),
        Some(Command::ImportPsins { file }) => run_import_psins(&file),
        Some(Command::ExportPsins { file }) => run_export_psins(&file),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::BadInput(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
        Err(Failure::Output(message)) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Why a command stopped: bad input exits 2, a failed write 1.
enum Failure {
    BadInput(String),
    Output(String),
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

fn load(file: &Path) -> Result<Scenario, Failure> {
    let scenario = Scenario::from_file(file).map_err(|e| Failure::BadInput(e.to_string()))?;
    // Validated again as the engine's input: a refusal there names the file too.
    scenario.to_input().map_err(|e| invalid(file, e))?;
    Ok(scenario)
}

fn invalid(file: &Path, e: FieldError) -> Failure {
    Failure::BadInput(format!("{}: {e}", file.display()))
}

fn write_file(
    path: &Path,
    what: &str,
    body: impl FnOnce(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>,
) -> Result<(), Failure> {
    std::fs::File::create(path)
        .and_then(|f| {
            let mut w = std::io::BufWriter::new(f);
            body(&mut w)?;
            w.flush()
        })
        .map_err(|e| Failure::Output(format!("{}: cannot write the {what}: {e}", path.display())))
}

fn write_stdout(body: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), Failure> {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    match body(&mut out).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        // A closed pipe (`| head`) is not an error worth a message.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::Output(format!("cannot write the output: {e}"))),
    }
}

fn run_simulate(
    file: &Path,
    json: bool,
    csv: Option<&Path>,
    samples: usize,
    exact_rate_hz: Option<f64>,
) -> Result<(), Failure> {
    let scenario = load(file)?;
    let input = scenario.to_input().map_err(|e| invalid(file, e))?;
    let exact = match exact_rate_hz {
        Some(hz) if !(hz.is_finite() && (0.1..=10_000.0).contains(&hz)) => {
            return Err(Failure::BadInput(format!(
                "--rate-hz: {hz} is not an update rate within 0.1 ..= 10000 Hz"
            )));
        }
        Some(hz) => Some(simulate_exact(&input, hz, samples)),
        None => None,
    };
    let exact_final = exact.as_ref().and_then(|s| s.last().copied());
    // A CSV is read as a table on an even time grid: sample exactly there.
    let options = PropagationOptions {
        exact_sample_times: csv.is_some(),
        ..Default::default()
    };
    warn_if_long(&input);
    // The periods are written as the engine completes them (JSON) or not kept at all (the
    // summary shows the first): memory stays flat however many periods the run holds.
    let mut run = None;
    write_stdout(|mut w| {
        run = Some(if json {
            run_and_write_json_with_final(
                &mut w,
                &scenario.name,
                &input,
                samples,
                options,
                exact_final,
            )?
        } else {
            let mut first = FirstPeriod::default();
            let mut run = simulate_streaming(&input, samples, options, &mut first);
            if let Some(last) = exact_final {
                run.final_sample = last;
            }
            write_summary(&mut w, &scenario.name, &run, first.0)?;
            run
        });
        Ok(())
    })?;
    if let Some(path) = csv {
        // A reader that closed standard output early (`| head`) still gets its CSV.
        let run = run.unwrap_or_else(|| {
            simulate_streaming(&input, samples, options, &mut FirstPeriod::default())
        });
        let samples = exact.as_deref().unwrap_or(&run.samples);
        write_file(path, "CSV", |w| write_csv_samples(w, &input, samples))?;
    }
    Ok(())
}

/// Says on standard error when a run will take long: a scheme that never returns to its start is
/// walked piece by piece (about a microsecond a piece), and its JSON holds every period.
fn warn_if_long(input: &rins_explorer::engine::simulation::SimulationInput) {
    if let Some(pieces) = rins_explorer::engine::simulation::general_path_pieces(input) {
        if pieces > 2e6 {
            let periods = (input.duration_s / input.scheme.period_s()).ceil();
            eprintln!(
                "note: this scheme never returns to its start, so the run walks {periods:.0} periods ({pieces:.2e} pieces) one by one: expect about {:.0} s and {periods:.0} entries in \"periods\"",
                pieces * 1e-6
            );
        }
    }
}

fn parse_schemes(
    file: &Path,
    scenario: &Scenario,
    names: Option<&[String]>,
) -> Result<Vec<SchemeChoice>, Failure> {
    let Some(names) = names else {
        return Ok(SchemeChoice::defaults_for(scenario));
    };
    let mut choices = Vec::new();
    for name in names.iter().map(|n| n.trim()).filter(|n| !n.is_empty()) {
        let choice = SchemeChoice::from_name(name).ok_or_else(|| {
            Failure::BadInput(format!(
                "--schemes: unknown scheme \"{name}\" (known: static, continuous, reversing, four-position, dual-axis-8, dual-axis-16, file)"
            ))
        })?;
        if !choices.contains(&choice) {
            choices.push(choice);
        }
    }
    if choices.is_empty() {
        return Err(Failure::BadInput("--schemes: no scheme named".into()));
    }
    // Each scheme's scenario must pass the same validation as a file.
    for c in &choices {
        c.apply(scenario).to_input().map_err(|e| invalid(file, e))?;
    }
    Ok(choices)
}

fn run_compare(
    file: &Path,
    schemes: Option<&[String]>,
    json: bool,
    csv: Option<&Path>,
) -> Result<(), Failure> {
    let scenario = load(file)?;
    let choices = parse_schemes(file, &scenario, schemes)?;
    let runs = compare(&scenario, &choices).map_err(|e| invalid(file, e))?;
    if let Some(path) = csv {
        write_file(path, "CSV", |w| write_compare_csv(w, &runs))?;
    }
    write_stdout(|mut w| {
        if json {
            write_value(&mut w, &compare_json(&scenario.name, &runs))
        } else {
            writeln!(
                w,
                "scenario: {} (ranked by the position error at the end)",
                scenario.name
            )?;
            for (i, r) in runs.iter().enumerate() {
                writeln!(
                    w,
                    "{:>2}. {:<14} {:>12.1} m at the end, {:>12.1} m at most",
                    i + 1,
                    r.choice.name(),
                    r.output.final_sample.position_error_m,
                    r.max_position_error_m
                )?;
            }
            Ok(())
        }
    })
}

fn run_budget(
    file: &Path,
    json: bool,
    csv: Option<&Path>,
    monte_carlo: Option<(usize, u64)>,
) -> Result<(), Failure> {
    let scenario = load(file)?;
    let draws = match monte_carlo {
        Some((n, seed)) => Some(
            rins_explorer::design::monte_carlo::monte_carlo(&scenario, n, seed)
                .map_err(|e| invalid(file, e))?,
        ),
        None => None,
    };
    let result = budget(&scenario).map_err(|e| invalid(file, e))?;
    let choices = SchemeChoice::defaults_for(&scenario);
    let matrix = sensitivity_matrix(&scenario, &choices, &UnitSizes::default())
        .map_err(|e| invalid(file, e))?;
    if let Some(path) = csv {
        write_file(path, "CSV", |w| write_budget_csv(w, &result, &matrix))?;
    }
    write_stdout(|mut w| {
        if json {
            let mut v = budget_json(&scenario.name, &result, &matrix);
            if let Some(mc) = &draws {
                v["monte_carlo"] = monte_carlo_json(mc);
            }
            write_value(&mut w, &v)
        } else {
            write_budget_summary(&mut w, &scenario.name, &result, draws.as_ref())
        }
    })
}

/// The budget as text: the rms at the end and at its largest, the Monte Carlo's rms, and each
/// term's share (constant terms, then the noise, which no calibration removes).
fn write_budget_summary(
    w: &mut dyn Write,
    name: &str,
    result: &rins_explorer::design::budget::Budget,
    draws: Option<&rins_explorer::design::monte_carlo::MonteCarlo>,
) -> std::io::Result<()> {
    let last = result.final_sample();
    writeln!(w, "scenario: {name}")?;
    writeln!(
        w,
        "rms position error at {:.1} h: {:.1} m (nominal {:.1} m)",
        last.t_s / 3600.0,
        last.position_error_m_rms,
        result.nominal.final_sample.position_error_m
    )?;
    let max = result.max_sample();
    writeln!(
        w,
        "largest rms position error: {:.1} m at {:.1} h",
        max.position_error_m_rms,
        max.t_s / 3600.0
    )?;
    if result.terms.is_empty() && result.noise.is_empty() {
        writeln!(
            w,
            "no term has a sigma: add <table>_sigma tables (or random-error tables) to the file"
        )?;
    }
    if let Some(mc) = draws {
        writeln!(
            w,
            "Monte Carlo, {} draws: rms position error {:.1} m",
            mc.position_errors_m.len(),
            mc.rms_position_error_m()
        )?;
    }
    for t in &result.terms {
        writeln!(
            w,
            "  {:<34} sigma {:>10} {:<6} {:>6.1} % of the position variance",
            t.term.name(),
            t.sigma,
            t.term.table.unit(),
            100.0 * t.position_variance_share
        )?;
    }
    for n in &result.noise {
        writeln!(
            w,
            "  {:<34} noise {:>10} {:<11} {:>6.1} % of the position variance (no calibration removes it)",
            n.name(),
            n.value,
            n.table.unit(),
            100.0 * n.position_variance_share
        )?;
    }
    Ok(())
}

fn run_optimise(args: &OptimiseArgs) -> Result<(), Failure> {
    use rins_explorer::design::optimise::{optimise, parse_excursion, Options};
    let scenario = load(&args.file)?;
    let max_excursion_deg = match &args.max_excursion_deg {
        Some(text) => parse_excursion(text).map_err(Failure::BadInput)?,
        None => [None, None],
    };
    let options = Options {
        max_excursion_deg,
        max_rate_deg_s: args.max_rate_deg_s,
        max_period_s: args.max_period_s,
        max_turns_per_h: args.max_turns_per_h,
        seed: args.seed,
        max_seconds: args.max_seconds,
        max_evaluations: args.max_evaluations,
    };
    let started = std::time::Instant::now();
    let clock = move || started.elapsed().as_secs_f64();
    let outcome = optimise(&scenario, &options, &clock).map_err(|e| invalid(&args.file, e))?;
    write_stdout(|mut w| {
        if args.json {
            let v = rins_explorer::report::optimise::optimise_json(&scenario.name, &outcome);
            write_value(&mut w, &v)
        } else {
            rins_explorer::report::optimise::write_optimise_summary(w, &scenario.name, &outcome)
        }
    })
}

fn run_import_psins(file: &Path) -> Result<(), Failure> {
    // Size first, as for a scenario: a path to a device must not fill memory.
    let bytes = rins_explorer::scenario::read_scenario_bytes(file)
        .map_err(|e| Failure::BadInput(e.to_string()))?;
    let text = String::from_utf8(bytes)
        .map_err(|_| Failure::BadInput(format!("{}: not a text file", file.display())))?;
    let name = file.file_stem().map_or_else(
        || "PSINS table".to_owned(),
        |s| s.to_string_lossy().into_owned(),
    );
    let scenario = rins_explorer::design::optimise::psins::import(&text, &name)
        .map_err(|e| Failure::BadInput(format!("{}: {e}", file.display())))?;
    write_stdout(|w| write!(w, "{}", scenario.to_toml_string()))
}

fn run_export_psins(file: &Path) -> Result<(), Failure> {
    let scenario = load(file)?;
    let table = rins_explorer::design::optimise::psins::export(&scenario)
        .map_err(|e| Failure::BadInput(format!("{}: {e}", file.display())))?;
    write_stdout(|w| write!(w, "{table}"))
}
