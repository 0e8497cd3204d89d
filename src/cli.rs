//! The `cpva` command line: its arguments, and [`run`], which carries a
//! parsed command out against a catalogue and two writers (the binary in
//! `src/main.rs` passes the real catalogue, standard output and standard
//! error; tests pass planted claims and buffers).
//!
//! Every command writes through [`put`]: when the reader of standard output
//! goes away (`cpva list | head -1`), the command stops quietly with the
//! status it would have had; any other write error is reported and exits 1.

use crate::claim::{Claim, DEFAULT_CASES, DEFAULT_SEED, RunConfig};
use crate::report::{self, Rounding, Style};
use clap::{Parser, Subcommand, ValueEnum};
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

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

/// The unknown-id message: the closest ids first ("did you mean"), then
/// every valid id.
pub fn unknown_id(id: &str, catalogue: &[&'static dyn Claim], what: &str) -> String {
    unknown_ids(&[id], catalogue, what)
}

/// The message for several unknown ids: each with its suggestions, then the
/// valid ids once.
pub fn unknown_ids(unknown: &[&str], catalogue: &[&'static dyn Claim], what: &str) -> String {
    let ids: Vec<&str> = catalogue.iter().map(|c| c.meta().id).collect();
    let mut text = String::new();
    for id in unknown {
        text.push_str(&format!("error: unknown claim id '{id}'{what}\n"));
        let near = nearest(id, &ids);
        if !near.is_empty() {
            text.push_str(&format!("  did you mean {}?\n", near.join(" or ")));
        }
    }
    text.push_str(&format!("\nvalid ids:\n  {}\n", ids.join("\n  ")));
    text
}

/// The ids within a small edit distance of `id` (at most a third of its
/// length, at least 1), nearest first; or those that contain it.
pub fn nearest<'a>(id: &str, ids: &[&'a str]) -> Vec<&'a str> {
    let id = id.to_lowercase();
    let id = id.as_str();
    let limit = (id.chars().count() / 3).max(1);
    let mut scored: Vec<(usize, &str)> = ids
        .iter()
        .map(|c| (edit_distance(id, c), *c))
        .filter(|(d, _)| *d <= limit)
        .collect();
    if scored.is_empty() && id.len() >= 3 {
        scored = ids
            .iter()
            .filter(|c| c.contains(id))
            .map(|c| (c.len() - id.len(), *c))
            .collect();
    }
    scored.sort();
    scored.into_iter().take(3).map(|(_, c)| c).collect()
}

/// Levenshtein distance over characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (here + 1)
                .min(row[j] + 1)
                .min(prev + usize::from(ca != *cb));
            prev = here;
        }
    }
    row[b.len()]
}

#[allow(clippy::too_many_arguments)]
fn verify(
    catalogue: &[&'static dyn Claim],
    only: &[String],
    config: RunConfig,
    json: bool,
    style: Style,
    quiet: bool,
    progress: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let unknown: Vec<&str> = only
        .iter()
        .map(String::as_str)
        .filter(|id| !catalogue.iter().any(|c| c.meta().id == *id))
        .collect();
    if !unknown.is_empty() {
        let _ = write!(err, "{}", unknown_ids(&unknown, catalogue, " for --only"));
        return USAGE;
    }
    if let Some(k) = config.case
        && k > config.cases as usize
    {
        let _ = writeln!(
            err,
            "error: --case {k}: a run of {} drawn cases has cases 0 to {} (0 is the stored counterexample where a claim has one); raise --cases to reach case {k}",
            config.cases, config.cases
        );
        return USAGE;
    }
    let selected: Vec<&'static dyn Claim> = catalogue
        .iter()
        .copied()
        .filter(|c| only.is_empty() || only.iter().any(|id| id == c.meta().id))
        .collect();
    let reports = run_claims(&selected, &config, progress);
    let status = if report::all_ok(&reports) { OK } else { FAILED };
    let text = if json {
        let value = report::to_json(&reports, &config, Rounding::Digits);
        serde_json::to_string_pretty(&value).expect("JSON of plain data") + "\n"
    } else if quiet {
        report::to_summary(&reports, &config, Rounding::Digits, style)
    } else {
        report::to_table(&reports, &config, Rounding::Digits, style)
    };
    put(out, err, &text, status)
}

fn derive(
    catalogue: &[&'static dyn Claim],
    id: &str,
    (latex, json, symbolic): (bool, bool, bool),
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let Some(claim) = catalogue.iter().find(|c| c.meta().id == id) else {
        let _ = write!(err, "{}", unknown_id(id, catalogue, ""));
        return USAGE;
    };
    // answered from the catalogue's metadata, without running any check
    if !claim.has_exact() {
        let with: Vec<&str> = catalogue
            .iter()
            .filter(|c| c.has_exact())
            .map(|c| c.meta().id)
            .collect();
        let _ = writeln!(
            err,
            "error: claim '{id}' has no exact derivation (it is checked numerically: see `cpva verify --only {id}`)\n\nclaims with one:\n  {}",
            with.join("\n  ")
        );
        return USAGE;
    }
    if symbolic && !claim.has_general() {
        let with: Vec<&str> = catalogue
            .iter()
            .filter(|c| c.has_general())
            .map(|c| c.meta().id)
            .collect();
        let _ = writeln!(
            err,
            "error: claim '{id}' has no derivation for every N yet (its exact check takes N = 1..=64: drop --symbolic)\n\nclaims with one:\n  {}",
            with.join("\n  ")
        );
        return USAGE;
    }
    let Some(mut exact) = claim.exact_report() else {
        let _ = writeln!(
            err,
            "error: claim '{id}' declares an exact check but produced no report"
        );
        return FAILED;
    };
    let meta = claim.meta();
    // the verdict of the whole exact check (both parts must agree)
    let verdict = crate::claim::exact_verdict(&exact, meta.correction.is_some());
    if symbolic {
        match exact.general.take() {
            Some(g) => exact = *g,
            None => {
                let _ = writeln!(
                    err,
                    "error: claim '{id}' produced no derivation for every N"
                );
                return FAILED;
            }
        }
    }
    let status = if verdict.acceptable() { OK } else { FAILED };
    put(
        out,
        err,
        &report::derivation_text(meta, &exact, latex, json),
        status,
    )
}

fn model(file: &Path, json: bool, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    let summary = crate::system::Summary::of(&system);
    let written = if json {
        report::model::write_json(&system, &summary, out)
    } else {
        report::model::write_text(&system, &summary, out)
    };
    match written.and_then(|()| out.flush()) {
        Ok(()) => OK,
        Err(e) if e.kind() == ErrorKind::BrokenPipe => OK,
        Err(e) => {
            let _ = writeln!(err, "error: cannot write the output: {e}");
            FAILED
        }
    }
}

/// `A..B` as two numbers.
fn parse_range(text: &str) -> Result<(f64, f64), String> {
    let (a, b) = text
        .split_once("..")
        .ok_or_else(|| format!("expected A..B (for example 2.5..5.5), got {text:?}"))?;
    let number = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|e| format!("{t:?} is not a number ({e})"))
    };
    Ok((number(a)?, number(b)?))
}

/// An increasing range.
fn increasing(range: (f64, f64)) -> Result<(f64, f64), String> {
    if range.0 < range.1 {
        Ok(range)
    } else {
        Err(format!(
            "{}..{}: the first must be below the last",
            range.0, range.1
        ))
    }
}

/// A range of tuning orders within the accepted orders.
fn parse_order_range(text: &str) -> Result<(f64, f64), String> {
    let (lo, hi) = crate::system::layout::ORDER_RANGE;
    let r = parse_range(text)?;
    for v in [r.0, r.1] {
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            return Err(format!("a tuning order must lie in [{lo}, {hi}], got {v}"));
        }
    }
    increasing(r)
}

/// A range of positive speeds.
fn parse_speed_range(text: &str) -> Result<(f64, f64), String> {
    let r = parse_range(text)?;
    for v in [r.0, r.1] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!(
                "a speed must be a positive number of rad/s (at rest the absorbers have no restoring force), got {v}"
            ));
        }
    }
    increasing(r)
}

/// The most revolutions `cpva simulate` integrates in one run.
pub const MAX_REVOLUTIONS: f64 = 100_000.0;

/// The most drawn cases per claim `cpva verify` takes (a run of 73 claims
/// at this many takes hours; the catalogue is checked at 64).
pub const MAX_CASES: u32 = 10_000;

/// A count of points between 2 and `max`.
fn parse_points(text: &str, max: usize) -> Result<usize, String> {
    parse_count(text, 2, max)
}

/// A whole number from `min` to `max`.
fn parse_count(text: &str, min: usize, max: usize) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(k) if (min..=max).contains(&k) => Ok(k),
        _ => Err(format!(
            "must be a whole number from {min} to {max}, got {text}"
        )),
    }
}

fn parse_samples(text: &str) -> Result<usize, String> {
    parse_count(text, 1, crate::response::tolerance::MAX_SAMPLES)
}

fn parse_sweep_points(text: &str) -> Result<usize, String> {
    parse_points(text, crate::response::table::MAX_POINTS)
}

fn parse_speed_points(text: &str) -> Result<usize, String> {
    parse_points(text, crate::modal::table::MAX_SPEEDS)
}

fn parse_revolutions(text: &str) -> Result<f64, String> {
    let r: f64 = text
        .trim()
        .parse()
        .map_err(|e| format!("{text:?} is not a number ({e})"))?;
    if r.is_finite() && r > 0.0 && r <= MAX_REVOLUTIONS {
        Ok(r)
    } else {
        Err(format!(
            "the number of revolutions must be positive and at most {MAX_REVOLUTIONS}, got {text}"
        ))
    }
}

fn parse_rtol(text: &str) -> Result<f64, String> {
    let r: f64 = text
        .trim()
        .parse()
        .map_err(|e| format!("{text:?} is not a number ({e})"))?;
    if (1e-14..=1e-3).contains(&r) {
        Ok(r)
    } else {
        Err(format!(
            "the tolerance must lie between 1e-14 and 1e-3, got {text}"
        ))
    }
}

/// A system file, read and validated, or the message (already written).
fn system_file(file: &Path, err: &mut dyn Write) -> Option<crate::system::System> {
    let text = match read_bounded(file) {
        Ok(t) => t,
        Err(e) => {
            let _ = writeln!(err, "error: cannot read {}: {e}", file.display());
            return None;
        }
    };
    match crate::system::System::from_toml(&text) {
        Ok(system) => Some(system),
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            None
        }
    }
}

fn response(file: &Path, json: bool, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    let rows = match crate::response::table::table(&system) {
        Ok(rows) => rows,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    let extras = response_extras(&system, &rows);
    if json {
        match report::response::json(&system, &rows, &extras) {
            Ok(text) => put(out, err, &text, OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        }
    } else {
        put(
            out,
            err,
            &report::response::text(&system, &rows, &extras),
            OK,
        )
    }
}

/// What `cpva response` shows beside its table: order 0, the swings, and
/// how far the circular paths' softening moves the rotor at each order.
fn response_extras(
    system: &crate::system::System,
    rows: &[crate::response::table::Row],
) -> report::response::Extras {
    let departures = rows
        .iter()
        .map(|row| {
            let st = row.steady.as_ref().ok()?;
            let locked = row.locked.as_ref().ok().map_or(0.0, |l| {
                crate::response::translation(l) + row.arm * l[2].norm()
            });
            // nothing to measure against, or nothing swings
            if locked <= row.noise || st.absorbers.iter().all(|s| s.norm() == 0.0) {
                return None;
            }
            Some(crate::simulate::detuning::departure(
                system,
                &row.harmonic,
                st,
                locked,
                row.arm,
            ))
        })
        .collect();
    report::response::Extras {
        equilibrium: crate::response::table::equilibrium(system),
        mean: crate::response::table::mean(system),
        swings: crate::response::table::swings(system, rows),
        departures,
    }
}

/// A progress line on standard error for `total` steps of `what` (a
/// hundred updates at most), or nothing when `enabled` is false.
fn progress_bar(total: usize, what: &'static str, enabled: bool) -> impl FnMut(usize) {
    let step = (total / 100).max(1);
    move |k: usize| {
        if enabled && (k.is_multiple_of(step) || k == total) {
            let mut stderr = std::io::stderr().lock();
            let _ = write!(stderr, "\r\x1b[2K[{k}/{total}] {what}");
            if k == total {
                let _ = writeln!(stderr);
            }
        }
    }
}

/// The stage a dense modal solve is in, on one line of standard error
/// (with the seconds since the solve began).
fn stage_line(enabled: bool) -> impl FnMut(crate::modal::Stage) {
    let start = std::time::Instant::now();
    move |stage| {
        if enabled {
            let _ = write!(
                std::io::stderr().lock(),
                "\r\x1b[2K[{:.1} s] modes: {stage}",
                start.elapsed().as_secs_f64()
            );
        }
    }
}

/// The options of `cpva sweep`.
struct SweepArgs {
    group: usize,
    orders: (f64, f64),
    points: usize,
    json: bool,
    plot: Option<PathBuf>,
    progress: bool,
}

/// The first line of a figure `cpva sweep` writes, by which a later run
/// knows it may replace the file.
const SWEEP_MARK: &str = "<!-- written by cpva sweep -->";

/// The first line of a figure `cpva modes` writes.
const MODES_MARK: &str = "<!-- written by cpva modes -->";

/// What every figure cpva writes begins with: a figure that begins so may
/// be replaced by another.
const PLOT_MARK: &str = "<!-- written by cpva ";

fn sweep(file: &Path, args: &SweepArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    // refuse a plot file that is not ours before computing anything
    if let Some(plot) = &args.plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let mut progress = progress_bar(args.points, "tuning orders", args.progress);
    let result = match crate::response::table::sweep(
        &system,
        args.group,
        args.orders,
        args.points,
        &mut progress,
    ) {
        Ok(r) => r,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    if let Some(plot) = &args.plot {
        let figure = report::response::sweep_figure(&result, 12);
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{SWEEP_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    let text = if args.json {
        match report::response::sweep_json(&result) {
            Ok(t) => t,
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                return FAILED;
            }
        }
    } else {
        report::response::sweep_csv(&result)
    };
    put(out, err, &text, OK)
}

/// The options of `cpva modes`.
struct ModesArgs {
    json: bool,
    speeds: Option<(f64, f64)>,
    points: usize,
    plot: Option<PathBuf>,
    progress: bool,
    damped: bool,
}

fn modes(file: &Path, args: &ModesArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    if args.speeds.is_some() && args.plot.is_none() && !args.json {
        let _ = writeln!(
            err,
            "error: --speeds draws a Campbell diagram: give --plot FILE.svg, --json, or both"
        );
        return USAGE;
    }
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    if let Some(plot) = &args.plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let mut stage = stage_line(args.progress);
    let listed = if args.damped {
        crate::modal::table::damped_reporting(&system, &mut stage)
    } else {
        crate::modal::table::table_reporting(&system, &mut stage)
    };
    if args.progress {
        // the stage line, cleared
        let _ = write!(std::io::stderr().lock(), "\r\x1b[2K");
    }
    let table = match listed {
        Ok(t) => t,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    let campbell = match args.speeds {
        None => None,
        Some(range) => {
            let total = args.points;
            let mut progress = progress_bar(total, "speeds", args.progress);
            match crate::modal::table::campbell(&system, range, total, &mut progress) {
                Ok(c) => Some(c),
                Err(e) => {
                    let _ = writeln!(err, "error: {}: {e}", file.display());
                    return FAILED;
                }
            }
        }
    };
    if let (Some(plot), Some(c)) = (&args.plot, &campbell) {
        let figure = report::modes::campbell_figure(c, "campbell");
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{MODES_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    if args.json {
        match report::modes::json(&system, &table, campbell.as_ref()) {
            Ok(text) => put(out, err, &text, OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        }
    } else {
        put(out, err, &report::modes::text(&system, &table), OK)
    }
}

/// What holds the rotor's mean speed in `cpva simulate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DriveChoice {
    /// A governor besides the constant torque.
    Speed,
    /// The constant torque alone.
    Torque,
}

/// A start swing in radians on the path.
fn parse_swing(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= 3.0 => Ok(v),
        _ => Err(format!(
            "must be a swing in radians on the path between -3 and 3 (a circular path ends at the half-turn, pi), got {text}"
        )),
    }
}

/// The options of `cpva simulate`.
struct SimulateArgs {
    settings: crate::simulate::Settings,
    drive: DriveChoice,
    start: Option<f64>,
    json: bool,
    plot: Option<PathBuf>,
    progress: bool,
}

/// The first line of a figure `cpva tolerance` writes.
const TOLERANCE_MARK: &str = "<!-- written by cpva tolerance -->";

#[allow(clippy::too_many_arguments)]
fn tolerance(
    file: &Path,
    spread: crate::response::tolerance::Spread,
    samples: usize,
    seed: u64,
    json: bool,
    plot: Option<&Path>,
    progress: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    if let Some(plot) = plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let total = samples * spread.kinds().len();
    let mut bar = progress_bar(total, "draws", progress);
    let study = match crate::response::tolerance::study(&system, spread, samples, seed, &mut bar) {
        Ok(s) => s,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    if let Some(plot) = plot {
        let figure = report::tolerance::figure(&study);
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{TOLERANCE_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    if json {
        match report::tolerance::json(&study) {
            Ok(t) => put(out, err, &t, OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        }
    } else {
        put(out, err, &report::tolerance::text(&study), OK)
    }
}

/// The first line of a figure `cpva simulate` writes.
const SIMULATE_MARK: &str = "<!-- written by cpva simulate -->";

fn simulate(file: &Path, args: &SimulateArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    if let Some(plot) = &args.plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let total = args.settings.revolutions.ceil() as usize;
    let mut bar = progress_bar(total, "revolutions", args.progress);
    let mut progress = |fraction: f64| bar((fraction * total as f64).round() as usize);
    let governor = match args.drive {
        DriveChoice::Speed => Some(crate::simulate::Governor::at(system.rotor.speed)),
        DriveChoice::Torque => None,
    };
    let run = crate::simulate::forced_start(&system, governor, args.start).and_then(|start| {
        crate::simulate::simulate_from(&system, &start, &args.settings, &mut progress)
    });
    let history = match run {
        Ok(h) => h,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    if let Some(plot) = &args.plot {
        let figure = report::simulate::history_figure(&history);
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{SIMULATE_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    let text = if args.json {
        match report::simulate::json(&system, &history, &args.settings) {
            Ok(t) => t,
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                return FAILED;
            }
        }
    } else {
        report::simulate::csv(&system, &history)
    };
    put(out, err, &text, OK)
}

/// A plot may go where nothing is, or over a figure an earlier `cpva
/// sweep`, `cpva modes` or `cpva simulate` wrote.
fn check_plot_target(path: &Path) -> Result<(), String> {
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == ErrorKind::NotFound => {
            let parent = path
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new("."));
            if parent.is_dir() {
                Ok(())
            } else {
                Err(format!("its folder {} does not exist", parent.display()))
            }
        }
        Err(e) => Err(e.to_string()),
        Ok(m) if !m.is_file() => Err("exists and is not a regular file; not replaced".into()),
        Ok(_) => {
            let head = read_bounded(path).unwrap_or_default();
            if head.starts_with(PLOT_MARK) {
                Ok(())
            } else {
                Err("exists and was not written by cpva sweep, cpva modes or cpva simulate; not replaced (remove it or choose another name)".into())
            }
        }
    }
}

/// Write the figure beside its target and move it into place, so that a
/// failure leaves no partial file.
fn write_plot(path: &Path, svg: &str) -> Result<(), String> {
    check_plot_target(path)?;
    let name = path
        .file_name()
        .ok_or("has no file name")?
        .to_string_lossy()
        .into_owned();
    let staging = path.with_file_name(format!(".{name}.cpva-{}", std::process::id()));
    let result = std::fs::write(&staging, svg)
        .and_then(|()| std::fs::rename(&staging, path))
        .map_err(|e| e.to_string());
    if result.is_err() {
        let _ = std::fs::remove_file(&staging);
    }
    result
}

/// The largest system file read, in bytes: far above any real layout (a
/// file at the absorber limit is well under a megabyte).
pub const MAX_FILE_BYTES: u64 = 8 << 20;

/// Read at most [`MAX_FILE_BYTES`] of a file, a device or a pipe alike
/// (`/dev/stdin`, `/dev/zero`): one byte more is refused.
fn read_bounded(file: &Path) -> Result<String, String> {
    use std::io::Read;
    if std::fs::metadata(file).is_ok_and(|m| m.is_dir()) {
        return Err("is a folder, not a system file".to_string());
    }
    let handle = std::fs::File::open(file).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    handle
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!(
            "more than the limit of {MAX_FILE_BYTES} bytes for a system file"
        ));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))
}
