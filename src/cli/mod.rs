//! The `cpva` command line: its arguments, and [`run`], which carries a
//! parsed command out against a catalogue and two writers (the binary in
//! `src/main.rs` passes the real catalogue, standard output and standard
//! error; tests pass planted claims and buffers).
//!
//! Every command writes through [`put`]: when the reader of standard output
//! goes away (`cpva list | head -1`), the command stops quietly with the
//! status it would have had; any other write error is reported and exits 1.
//!
//! This file holds the arguments and the dispatch; each command has a file
//! of its own (`verify`, `derive`, `model`, `response`, `sweep`, `modes`,
//! `tolerance`, `simulate`), beside the value parsers (`args`), the file
//! guards and output marks (`files`), the progress lines (`progress`) and
//! the suggestions for an unknown id (`suggest`).

use crate::claim::{Claim, DEFAULT_CASES, DEFAULT_SEED, RunConfig};
use crate::report::{self, Rounding, Style};
use clap::{Parser, Subcommand, ValueEnum};
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

mod args;
mod derive;
mod files;
mod model;
mod modes;
mod progress;
mod response;
mod simulate;
mod suggest;
mod sweep;
mod tolerance;
mod verify;

pub use args::*;
use derive::*;
pub use files::*;
use model::*;
use modes::*;
use progress::*;
use response::*;
pub use simulate::*;
pub use suggest::*;
use sweep::*;
use tolerance::*;
use verify::*;

/// Machine checks of the CPVA tuning theorems (Shi, Shaw & Parker, 2013).
///
/// Every step of the paper's argument is a claim: a printed equation or
/// sentence, an independent computation it is compared with, and negative
/// controls (plausible wrong variants that the same check must reject).
#[derive(Parser, Debug)]
#[command(name = "cpva", version, about, long_about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// When to colour the verdicts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ColorChoice {
    /// On a terminal, unless the environment variable `NO_COLOR` is set
    /// (to anything but the empty string).
    Auto,
    /// Always (also into a pipe or a file).
    Always,
    /// Never.
    Never,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run the claim catalogue and print the claims table (or JSON).
    ///
    /// Claims run in parallel, one per core. A failing or undecided case is
    /// shown with the command that reruns it alone (`--only ID --seed S
    /// --case K`).
    ///
    /// An erratum is a verdict only when the printed form differs from the
    /// truth exactly as its correction declares (the table shows the
    /// declared difference and where it was confirmed).
    ///
    /// Exit status: 0 when every verdict is holds-exactly, holds-numerically
    /// or erratum, every negative control is rejected and every two controls
    /// of a claim are told apart; 1 otherwise; 2 for usage errors.
    Verify {
        /// Seed of the case generator; the same seed gives the same output.
        #[arg(long, default_value_t = DEFAULT_SEED)]
        seed: u64,
        /// Drawn cases per claim, 1 to 10000 (stored counterexamples are run
        /// on top).
        #[arg(long, default_value_t = DEFAULT_CASES, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_CASES)))]
        cases: u32,
        /// Run only these claims (ids as listed by `cpva list`).
        #[arg(long, num_args = 1.., value_name = "ID")]
        only: Vec<String>,
        /// Rerun only the case with this index (as a failing or undecided
        /// case is reported: 0 is a claim's stored counterexample where it
        /// has one, then the drawn cases). Needs `--only`.
        #[arg(long, value_name = "K", requires = "only")]
        case: Option<usize>,
        /// Print JSON (schema `cpva-verify`, with a version field).
        #[arg(long)]
        json: bool,
        /// Colour the verdicts: auto (on a terminal, unless NO_COLOR is
        /// set), always, or never.
        #[arg(long, value_enum, default_value_t = ColorChoice::Auto, value_name = "WHEN")]
        color: ColorChoice,
        /// No progress on standard error, and of the table only the claims
        /// that are not ok and the summary line (the JSON is unchanged).
        #[arg(long, short)]
        quiet: bool,
    },
    /// List the claim ids with their sources and titles.
    ///
    /// Exit status: 0 listed; 1 no claim names the equation; 2 usage error.
    List {
        /// Only the claims on this printed equation: those whose source names
        /// it (`Eq. (18)`, a range `Eqs. (14)-(23)`), the sentences that follow
        /// it (`after Eq. (18)`) and the claims beyond the paper that extend it
        /// (`extends Eq. (11)`).
        #[arg(long, value_name = "N")]
        equation: Option<u32>,
    },
    /// The coverage map: every numbered equation of the paper and every
    /// sentence of §2-§5 that states a result, with the claims that check it
    /// and its status (holds, erratum, noted: a slip of notation with nothing
    /// to compute, or not yet checked).
    ///
    /// The statuses are labels that the test suite holds against the
    /// verdicts both ways. Exit status: 0 printed, 2 usage error.
    Coverage {
        /// Print JSON (schema `cpva-coverage`, with a version field).
        #[arg(long)]
        json: bool,
    },
    /// Read a system file and print the matrices of Eq. (8): M, G, K_b and
    /// K_Omega in the coordinates q = (x, y, mu, s...), and, when the file
    /// has substructures, the force vector of Eq. (10) order by order.
    ///
    /// Exit status: 0 printed; 1 the file cannot be read or is invalid (the
    /// message names the field and the rule); 2 usage error.
    Model {
        /// The system file (TOML; see examples/ and the book's reference).
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// Print JSON (schema `cpva-model`, with a version field).
        #[arg(long)]
        json: bool,
    },
    /// Read a system file with substructures and print the steady response
    /// of the linear model, Eq. (8), to the substructure loads of §2, order
    /// by order, against the same rotor with its absorbers locked.
    ///
    /// Each forced order n (frequency n Omega in the rotating frame) is
    /// solved on its own, exactly at exact tuning: an undamped absorber
    /// tuned to the order is a constraint on the rotor, and a group of three
    /// or more so tuned holds the rotor still (translation 0, not a small
    /// number). A forcing that drives a free undamped mode at its own
    /// frequency is reported as a resonance in its row. An unbalanced
    /// layout (beyond the paper) responds about its relative equilibrium,
    /// printed above the table; with a damped bearing it has no steady
    /// state and is refused.
    ///
    /// Beside each rotating-frame order the table gives the same forcing's
    /// order in the fixed frame (4F: a forward whirl at 4 per revolution).
    /// Above it, order 0: the rotor's static deflection by the loads' mean
    /// force, and under the mean torque, undriven, the rotor's acceleration
    /// and the absorbers' offset (Eq. (21)). Below it, what an absorber is
    /// sized by: the arc |s| (m) and the swing |s| / r (rad, deg) of each
    /// group and single absorber per order and summed over the orders,
    /// with a warning where the sum passes 0.2 rad (the largest swing the
    /// catalogue checks the circular paths at), where it passes the path's
    /// half-turn, and where the paths' softening, n (1 - theta^2 / 16),
    /// moves the rotor by more than 5 % of the locked rotor's response.
    ///
    /// Exit status: 0 printed (resonances and warnings included); 1 the file cannot be
    /// read, is invalid, has no substructures, or is unbalanced with a
    /// damped bearing or without a relative equilibrium; 2 usage error.
    Response {
        /// The system file (TOML; see examples/ and the book's reference).
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// Print JSON (schema `cpva-response`, with a version field): the
        /// relative equilibrium an unbalanced layout is solved about (null
        /// when balanced); per order the force (complex amplitudes [re, im]
        /// of F_x, F_y, T with a cos + b sin written a - i b, and its
        /// whirls), the response (x, y, mu, every absorber, the absorbers at
        /// exact tuning and those near it, how many absorber modes are left
        /// free), the locked rotor, or the error.
        #[arg(long)]
        json: bool,
    },
    /// How a layout holds its cancellation when each absorber is made a
    /// little off: a seeded tolerance study on the file.
    ///
    /// Each absorber's order (its arm kept, so the layout stays balanced),
    /// mass and angle get errors drawn uniformly in [-s, s], independently:
    /// one kind at a time, then all together. At every order the loads
    /// force to which an absorber of the perfect layout is tuned (with the
    /// file's damping), the residual is the rotor's response (sqrt(|x|^2 + |y|^2) +
    /// L |mu|) over the locked rotor's: the median, 90 % and largest over
    /// the draws, how it scales with the error (first order, second order,
    /// or not vanishing: claims x-mistuning and x-imbalance), the
    /// first-order law's value at s beside the sampled one, and the kinds
    /// ranked. Mass and angle errors unbalance the rotor: with a damped
    /// bearing there is then no steady state and that kind is refused.
    ///
    /// Exit status: 0 written; 1 the file cannot be read, is invalid, has
    /// no substructures or no absorber tuned to a forced order,
    /// or the plot cannot be written; 2 usage error.
    Tolerance {
        /// The system file (TOML), with a `[substructures]` table.
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// The spread of each kind, e.g. `order=0.5%,mass=1%,angle=0.2deg`
        /// (order and mass relative, below 50 %; angle in deg or rad,
        /// below 10 deg).
        #[arg(long, value_parser = crate::response::tolerance::Spread::parse)]
        spread: crate::response::tolerance::Spread,
        /// Draws per kind (1 to 100000).
        #[arg(long, default_value_t = 64, value_name = "K", value_parser = parse_samples)]
        samples: usize,
        /// Seed of the draws; the same seed gives the same output.
        #[arg(long, default_value_t = DEFAULT_SEED)]
        seed: u64,
        /// Print JSON (schema `cpva-tolerance`, with every draw's residual).
        #[arg(long)]
        json: bool,
        /// Also draw the residuals' distributions as an SVG figure into
        /// this file. An existing file is replaced only if an earlier cpva
        /// plot wrote it.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// No progress bar on standard error.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Sweep the tuning order of one group and print the rotor's steady
    /// response at every forced order against it (CSV by default).
    ///
    /// The group's path radius follows the tuning, r = l / n^2, its pivot
    /// stays. Columns: tuning_order, then translation_n and rotation_n for
    /// each forced order n (empty where there is no steady state: a
    /// resonance). The locked-absorber baseline is in the JSON.
    ///
    /// Exit status: 0 written; 1 the file cannot be read or is invalid, or
    /// the plot cannot be written; 2 usage error.
    Sweep {
        /// The system file (TOML).
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// The group to retune, numbered from 0 in the order of the file's
        /// `[[groups]]`.
        #[arg(long, value_name = "G")]
        group: usize,
        /// The range of tuning orders, e.g. `2.5..5.5` (within 0.01 to
        /// 1000, the first below the last).
        #[arg(long, value_name = "A..B", value_parser = parse_order_range)]
        orders: (f64, f64),
        /// Number of evenly spaced tuning orders, ends included (2 to
        /// 1000000).
        #[arg(long, default_value_t = 201, value_name = "K", value_parser = parse_sweep_points)]
        points: usize,
        /// Print JSON (schema `cpva-sweep`) instead of CSV.
        #[arg(long)]
        json: bool,
        /// Also draw the sweep as an SVG figure into this file: the
        /// response relative to the locked absorbers, per order, on a
        /// logarithmic axis (an exact zero marked on its floor, a resonance
        /// a gap). An existing file is replaced only if an earlier sweep
        /// wrote it.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// No progress bar on standard error.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Read a system file and list the modes of Eq. (11) at its speed:
    /// frequency (rad/s and as an order of Omega), type, whirl, the shares
    /// of the kinetic norm, which unit loads reach the mode, and the counts
    /// of each type. With `--speeds` and `--plot`, also draw the Campbell
    /// diagram of the layout (mode frequencies against speed, by type, with
    /// the groups' order lines).
    ///
    /// The modes are those of the undamped linear model about steady
    /// rotation, or with --damped those of the damped model (beyond the
    /// paper). An unbalanced layout is linearized about its relative
    /// equilibrium q0 (printed, and in the JSON as `equilibrium`; with
    /// --damped refused if it has a bearing damper, which leaves it none);
    /// the rigid-body rotation (a
    /// double zero eigenvalue) is not listed. Each row stands for a mode and
    /// its conjugate. A type is decided against the round-off of the
    /// eigenvector; modes of a cluster of equal eigenvalues are vectors of
    /// one subspace, and the counts are ranks of those subspaces. A mode
    /// whose eigenvalue has left the imaginary axis (the undamped layout
    /// flutters) is marked with its growth rate. A layout made only of
    /// groups is solved block by block from its cyclic symmetry (a
    /// thousand absorbers in under a second), any other densely (its cost
    /// grows as the cube of the absorber count: about 6 s at 1000 on
    /// these machines, where the stiffness is definite; the general
    /// route, above that speed or with --damped, takes several times
    /// longer). On a terminal the dense solve's stage is shown on standard
    /// error.
    ///
    /// Exit status: 0 printed; 1 the file cannot be read or is invalid, an
    /// unbalanced layout has no relative equilibrium, or the plot cannot be
    /// written; 2 usage error.
    Modes {
        /// The system file (TOML; see examples/ and the book's reference).
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// Print JSON (schema `cpva-modes`, with a version field): per mode
        /// lambda [re, im], frequency, order, kind, sigma (x = sigma i y,
        /// translational modes), content (kinetic shares), forcing (modal
        /// forcing of the unit-kinetic mode by the unit loads F_x = i F_y,
        /// F_x = -i F_y, F_x = F_y and the torque), reaction (the
        /// absorbers' net force and torque on the rotor, over the inertia
        /// force of the unit-kinetic mode at its frequency),
        /// roundoff, cluster_size, growth, shape; the counts; `damped`;
        /// `equilibrium` (q0 for an unbalanced layout, else null); with
        /// `--speeds`, the Campbell diagram's points.
        #[arg(long)]
        json: bool,
        /// The range of rotor speeds of the Campbell diagram, in rad/s, e.g.
        /// `10..400` (both positive, the first below the last). Needs
        /// `--plot` or `--json`.
        #[arg(long, value_name = "A..B", value_parser = parse_speed_range)]
        speeds: Option<(f64, f64)>,
        /// Number of evenly spaced speeds, ends included (2 to 10000).
        #[arg(long, default_value_t = 101, value_name = "K", requires = "speeds", value_parser = parse_speed_points)]
        points: usize,
        /// Draw the Campbell diagram as an SVG figure into this file. An
        /// existing file is replaced only if an earlier cpva plot wrote it.
        #[arg(long, value_name = "FILE.svg", requires = "speeds")]
        plot: Option<PathBuf>,
        /// No progress bar on standard error.
        #[arg(long, short)]
        quiet: bool,
        /// The modes of the damped model instead (beyond the paper): with
        /// the file's bearing and absorber dampers the eigenvalues leave the
        /// imaginary axis, and each row notes its decay rate -Re lambda and
        /// damping ratio -Re lambda / |lambda| (claim x-damped-modes checks
        /// the damped solve against the first-order rates at light
        /// damping; the forcing column is the undamped modal forcing of the
        /// damped shape). Solved densely; not with --speeds.
        #[arg(long, conflicts_with = "speeds")]
        damped: bool,
    },
    /// Simulate the nonlinear model in time, driven by the substructure
    /// loads of §2, and write its time history (CSV by default: a column
    /// t in seconds, then x, y, mu, s1, ... in metres, radians and metres
    /// of arc).
    ///
    /// The equations of motion come from the Lagrangian (not from Eq. (8)),
    /// with the file's damping; each substructure's reaction pushes at its
    /// attachment, in the directions of the turned rotor body, as a
    /// function of time at the mean speed. A constant drive torque balances
    /// the loads' mean torque (-N L S_0), so the rotor does not spin up.
    /// The rotor starts at rest in the turning frame, absorbers at the
    /// bottom of their paths (or at --start), with the rotation rate that
    /// keeps the rigid-body rotation from drifting. Integrated by
    /// Dormand-Prince 8(5,3) at the given tolerance, one sample interval at
    /// a time.
    ///
    /// The drive (--drive): `speed`, the default, holds the mean speed
    /// with a governor besides the constant torque, a torsional spring and
    /// damper on the rotation, -J_tot (sqrt 2 w_g mu' + w_g^2 mu) with w_g
    /// = Omega / 20: it takes the slow mean torques of second order in the
    /// vibration, so the rotation settles at an offset. Like any drive's
    /// stiffness it changes the vibration a little (0.7 % at order 4 of
    /// examples/four-bladed-damped.toml, where the absorbers have taken
    /// most of the rotation; cpva response and the catalogue's time-domain
    /// claims are the constant torque's). `torque` is the constant torque alone: the
    /// mean rotation then drifts as T_2 t^2 / (2 J_tot), T_2 the mean torque
    /// of the load force at the whirling rotor centre and of the bearing
    /// damper (claim x-drive-drift).
    ///
    /// Exit status: 0 written; 1 the file cannot be read, is invalid or has
    /// no substructures (and no --start), the integration fails, or the
    /// plot cannot be written; 2 usage error.
    Simulate {
        /// The system file (TOML), with a `[substructures]` table.
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// Revolutions to integrate (at most 100000).
        #[arg(long, value_name = "R", value_parser = parse_revolutions)]
        revolutions: f64,
        /// What holds the mean speed: `speed` (a governor besides the
        /// constant torque) or `torque` (the constant torque alone).
        #[arg(long, value_enum, default_value_t = DriveChoice::Speed)]
        drive: DriveChoice,
        /// Start every absorber this far along its path, in radians (the
        /// swing s / r, at most 3), at rest, the rotor at rest: a free
        /// vibration when the file has no substructures.
        #[arg(long, value_name = "THETA", value_parser = parse_swing)]
        start: Option<f64>,
        /// Samples written per revolution (4 to 4096).
        #[arg(long, default_value_t = 64, value_name = "K", value_parser = clap::value_parser!(u32).range(4..=4096))]
        samples: u32,
        /// Local relative tolerance of the integrator (1e-14 to 1e-3).
        #[arg(long, default_value_t = 1e-10, value_name = "TOL", value_parser = parse_rtol)]
        rtol: f64,
        /// Print JSON (schema `cpva-simulate`, with a version field)
        /// instead of CSV: the settings, the drive torque, the coordinate
        /// names and the samples t, q and the velocities qd.
        #[arg(long)]
        json: bool,
        /// Also draw the rotor's translation (m) and rotation (rad) against
        /// revolutions, in two panels, as an SVG figure into this file. An
        /// existing file is replaced only if an earlier cpva plot wrote it.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// No progress bar on standard error.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Print the exact derivation of a claim step by step: the inputs, each
    /// rule applied, the result, and its comparison with the printed form.
    ///
    /// One instance is shown in full (N = 4 where the check has it); the
    /// others are listed by their outcome.
    ///
    /// Exit status: 0 when the exact check holds (or is an erratum whose
    /// corrected form holds), 1 otherwise, 2 for usage errors (an unknown id,
    /// or a claim without an exact check).
    Derive {
        /// The claim id (see `cpva list`), e.g. eq04.
        #[arg(value_name = "ID")]
        id: String,
        /// Print LaTeX instead of text.
        #[arg(long, conflicts_with = "json")]
        latex: bool,
        /// Print JSON (the steps, and the comparison).
        #[arg(long)]
        json: bool,
        /// Print the derivation for every N and j (symbolic indices,
        /// nothing truncated), with its regimes of N and, for an erratum,
        /// the exact difference in each (eq04, eq05, eq07, eq17, eq18, eq22, eq23 have one).
        #[arg(long)]
        symbolic: bool,
    },
    /// Build the book: the paper's argument with the evidence beside every
    /// step, computed now from the catalogue at the default seed.
    ///
    /// The output folder must be new, empty, or one that an earlier
    /// `cpva book` wrote (it keeps a list of its files, with a hash of each,
    /// in `.cpva-book`); cpva refuses, before building, a folder with any
    /// other file in it or a file of the book edited since,
    /// the book's sources or a folder holding them, a folder whose parent
    /// does not exist, and a folder it cannot write. It stops with an error
    /// (and leaves any earlier output as it was) on an unknown directive, a
    /// claim that fails, a claim missing from the book or shown twice, a
    /// formula that does not parse, or a broken internal link. Exit status:
    /// 0 built, 1 not built, 2 usage error.
    Book {
        /// The book's sources (holding book.toml).
        #[arg(long, default_value = "book", value_name = "DIR")]
        book: PathBuf,
        /// Where to write the HTML (default: `out` inside the book folder).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// No progress on standard error and no summary line.
        #[arg(long, short)]
        quiet: bool,
    },
}

/// What the command runs on: whether standard output and standard error
/// are terminals, and whether `NO_COLOR` is set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Terminal {
    /// Standard output is a terminal.
    pub stdout: bool,
    /// Standard error is a terminal (progress is shown there).
    pub stderr: bool,
    /// `NO_COLOR` is set to a non-empty value.
    pub no_color: bool,
}

impl Terminal {
    /// The process's own.
    pub fn detect() -> Self {
        use std::io::IsTerminal;
        Terminal {
            stdout: std::io::stdout().is_terminal(),
            stderr: std::io::stderr().is_terminal(),
            no_color: std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()),
        }
    }
}

/// The exit status of a successful command.
pub const OK: u8 = 0;
/// The exit status of a command whose checks failed or whose input is bad.
pub const FAILED: u8 = 1;
/// The exit status of a usage error.
pub const USAGE: u8 = 2;

/// Write `text` to `out`, then return `status`: a reader that went away
/// (broken pipe) ends the output quietly with the same status; any other
/// write error is reported on `err` and gives [`FAILED`].
pub fn put(out: &mut dyn Write, err: &mut dyn Write, text: &str, status: u8) -> u8 {
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => status,
        Err(e) if e.kind() == ErrorKind::BrokenPipe => status,
        Err(e) => {
            let _ = writeln!(err, "error: cannot write the output: {e}");
            FAILED
        }
    }
}

/// Carry out a parsed command against `catalogue`, writing to `out` and
/// `err`; returns the exit status.
pub fn run(
    cli: Cli,
    catalogue: &[&'static dyn Claim],
    terminal: Terminal,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    match cli.command {
        Command::List { equation: None } => put(out, err, &report::list_text(catalogue), OK),
        Command::List { equation: Some(n) } => {
            let on: Vec<&'static dyn Claim> = catalogue
                .iter()
                .copied()
                .filter(|c| c.meta().source.equations().contains(&n))
                .collect();
            if on.is_empty() {
                let _ = writeln!(
                    err,
                    "error: --equation {n}: no claim names Eq. ({n}) (the paper numbers its equations 1 to 23; `cpva coverage` shows what checks each)"
                );
                return FAILED;
            }
            put(out, err, &report::list_text(&on), OK)
        }
        Command::Coverage { json } => match crate::proofs::coverage::map() {
            Ok(items) if json => put(out, err, &report::coverage::to_json(&items), OK),
            Ok(items) => put(out, err, &report::coverage::to_text(&items), OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        },
        Command::Verify {
            seed,
            cases,
            only,
            case,
            json,
            color,
            quiet,
        } => {
            let config = RunConfig { seed, cases, case };
            let style = match color {
                ColorChoice::Always => Style::Ansi,
                ColorChoice::Never => Style::Plain,
                ColorChoice::Auto if terminal.stdout && !terminal.no_color => Style::Ansi,
                ColorChoice::Auto => Style::Plain,
            };
            let progress = terminal.stderr && !quiet;
            verify(
                catalogue, &only, config, json, style, quiet, progress, out, err,
            )
        }
        Command::Derive {
            id,
            latex,
            json,
            symbolic,
        } => derive(catalogue, &id, (latex, json, symbolic), out, err),
        Command::Model { file, json } => model(&file, json, out, err),
        Command::Response { file, json } => response(&file, json, out, err),
        Command::Sweep {
            file,
            group,
            orders,
            points,
            json,
            plot,
            quiet,
        } => {
            let progress = terminal.stderr && !quiet;
            let args = SweepArgs {
                group,
                orders,
                points,
                json,
                plot,
                progress,
            };
            sweep(&file, &args, out, err)
        }
        Command::Modes {
            file,
            json,
            speeds,
            points,
            plot,
            quiet,
            damped,
        } => {
            let args = ModesArgs {
                json,
                speeds,
                points,
                plot,
                progress: terminal.stderr && !quiet,
                damped,
            };
            modes(&file, &args, out, err)
        }
        Command::Simulate {
            file,
            revolutions,
            drive,
            start,
            samples,
            rtol,
            json,
            plot,
            quiet,
        } => {
            let args = SimulateArgs {
                settings: crate::simulate::Settings {
                    revolutions,
                    samples_per_revolution: samples as usize,
                    rtol,
                    ..crate::simulate::Settings::default()
                },
                drive,
                start,
                json,
                plot,
                progress: terminal.stderr && !quiet,
            };
            simulate(&file, &args, out, err)
        }
        Command::Tolerance {
            file,
            spread,
            samples,
            seed,
            json,
            plot,
            quiet,
        } => tolerance(
            &file,
            spread,
            samples,
            seed,
            json,
            plot.as_deref(),
            terminal.stderr && !quiet,
            out,
            err,
        ),
        Command::Book {
            book,
            out: dir,
            quiet,
        } => {
            let progress = terminal.stderr && !quiet;
            match build_book(
                &book,
                dir.as_deref(),
                catalogue,
                &RunConfig::default(),
                progress,
            ) {
                Ok(_) if quiet => OK,
                Ok(summary) => put(out, err, &format!("{summary}\n"), OK),
                Err(e) => {
                    let _ = writeln!(err, "error: the book was not built\n{e}");
                    FAILED
                }
            }
        }
    }
}

/// Run claims in parallel, showing `[k/n] id` on standard error as each
/// finishes when `progress` is set (a terminal).
pub fn run_claims(
    claims: &[&'static dyn Claim],
    config: &RunConfig,
    progress: bool,
) -> Vec<crate::claim::ClaimReport> {
    if !progress {
        return crate::claim::run_all(claims, config, &|_| {});
    }
    let total = claims.len();
    let done = AtomicUsize::new(0);
    let reports = crate::claim::run_all(claims, config, &|id| {
        let count = done.fetch_add(1, Ordering::Relaxed) + 1;
        let mut stderr = std::io::stderr().lock();
        let _ = write!(stderr, "\r\x1b[2K[{count}/{total}] {id}");
        let _ = stderr.flush();
    });
    let _ = write!(std::io::stderr(), "\r\x1b[2K");
    reports
}

/// Build the book in `book` into `out`: check the output folder first (a
/// refusal comes before any claim runs), run the catalogue once, and hand
/// its reports to the book.
pub fn build_book(
    book: &Path,
    out: Option<&Path>,
    catalogue: &[&'static dyn Claim],
    config: &RunConfig,
    progress: bool,
) -> Result<report::book::BookSummary, String> {
    let prepared = report::book::prepare(book, out)?;
    let reports = run_claims(catalogue, config, progress);
    let inputs = report::book::Inputs {
        reports,
        coverage: crate::proofs::coverage::map()?,
        figures: crate::proofs::figures::all()?,
        help: help_pages(),
    };
    report::book::render(prepared, inputs, config)
}

/// The long help of the command line and of each subcommand, by name
/// (`""` for the top level), for the book's reference chapter.
pub fn help_pages() -> Vec<(String, String)> {
    use clap::CommandFactory;
    let names: Vec<String> = Cli::command()
        .get_subcommands()
        .map(|c| c.get_name().to_string())
        .collect();
    let mut pages = vec![(String::new(), Cli::command().render_long_help().to_string())];
    for name in names {
        let mut command = Cli::command();
        if let Some(sub) = command.find_subcommand_mut(&name) {
            pages.push((name, sub.render_long_help().to_string()));
        }
    }
    pages
}
