//! The `ringtire` command: steady-state Magic Formula, rigid-ring modes, road heights,
//! scenarios, the seed paper's study and benchmarks (`design.md` §1).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;

/// An error reported to the user in one line.
pub type CliResult = Result<(), Box<dyn std::error::Error>>;

/// Writes one line to standard output. A closed pipe (`ringtire modes | head`) ends the
/// output quietly instead of panicking as `println!` does.
pub fn say(line: impl std::fmt::Display) -> CliResult {
    use std::io::Write;
    match writeln!(std::io::stdout().lock(), "{line}") {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

#[derive(Parser)]
#[command(
    name = "ringtire",
    version,
    about = "Rigid-ring tire and vehicle dynamics on uneven roads"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Steady-state Magic Formula forces and moments for a table of conditions.
    Mf {
        /// Tire property file (.tir).
        #[arg(long)]
        tir: PathBuf,
        /// CSV with columns fz_N,kappa,alpha_rad,gamma_rad,vx_mps[,p_Pa].
        #[arg(long)]
        input: PathBuf,
        /// CSV to write: the input columns, then forces, moments and diagnostics.
        #[arg(long)]
        output: PathBuf,
    },
    /// Eigenmodes of the loaded, rolling rigid-ring tire (axle fixed, wheel free to spin).
    Modes {
        /// Tire property file (.tir).
        #[arg(long)]
        tir: PathBuf,
        /// Vertical load [N].
        #[arg(long = "fz-n", default_value_t = 4000.0, allow_negative_numbers = true)]
        fz_n: f64,
        /// Rolling speed [km/h].
        #[arg(
            long = "speed-kmh",
            default_value_t = 39.0,
            allow_negative_numbers = true
        )]
        speed_kmh: f64,
        /// Optional TOML file overriding rigid-ring parameters.
        #[arg(long)]
        ring: Option<PathBuf>,
        /// Print a JSON array instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Road heights at a table of world points.
    Road {
        /// OpenCRG road file.
        #[arg(long, conflicts_with = "road")]
        crg: Option<PathBuf>,
        /// Road description (TOML).
        #[arg(long)]
        road: Option<PathBuf>,
        /// CSV with columns x_m,y_m.
        #[arg(long)]
        input: PathBuf,
        /// CSV to write: x_m,y_m,z_m (and u_m,v_m for CRG).
        #[arg(long)]
        output: PathBuf,
    },
    /// Run one scenario (TOML) and write its results.
    Run {
        /// Scenario file.
        scenario: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
    /// Run the seed paper's studies.
    Paper {
        /// Output folder.
        #[arg(long, default_value = "results/paper")]
        out: PathBuf,
    },
    /// Measure speed on this machine (one core).
    Bench {
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Mf { tir, input, output } => commands::mf::run(&tir, &input, &output),
        Command::Modes {
            tir,
            fz_n,
            speed_kmh,
            ring,
            json,
        } => commands::modes::run(&tir, fz_n, speed_kmh, ring.as_deref(), json),
        Command::Road {
            crg,
            road,
            input,
            output,
        } => commands::road::run(crg.as_deref(), road.as_deref(), &input, &output),
        Command::Run { scenario, out } => commands::run::run(&scenario, &out),
        Command::Paper { out } => commands::paper::run(&out),
        Command::Bench { json } => commands::bench::run(json),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ringtire: {e}");
            ExitCode::FAILURE
        }
    }
}
