//! The `tutor` command line: list, run, explain and check lessons, and rasterize your own
//! clip-space triangles.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::{Parser, Subcommand};

use tutor::games101::{Frame, Shader};
use tutor::lesson::Outcome;
use tutor::lesson::{check_size, Lesson, RunContext};
use tutor::practice::{Implementation, Report, State, Verdict};
use tutor::render_cmd::{self, RenderArgs};
use tutor::{learn_cmd, lessons, report, Interpolation};

/// A tutor for the software rasterization pipeline (GAMES101 Assignment 3, tinyrenderer).
#[derive(Parser)]
#[command(name = "tutor", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the lessons with their titles and where your own functions stand.
    List,
    /// Run a lesson (or `all`): print it and write its images and index.html.
    Run {
        /// A lesson by id, number or name (`lesson3`, `3`, `interpolation`), or `all`.
        lesson: String,
        /// Output folder [default: out/<lesson>]; with `all`, each lesson gets DIR/<lesson>.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Your own model (OBJ) instead of the lesson's.
        #[arg(long, value_name = "OBJ")]
        model: Option<PathBuf>,
        /// Your own texture (PNG, JPEG) instead of the lesson's.
        #[arg(long, value_name = "IMG")]
        texture: Option<PathBuf>,
        /// Your own height map (lessons 6 and 7) instead of the lesson's.
        #[arg(long, value_name = "IMG")]
        height_map: Option<PathBuf>,
        /// Your own clip-space triangles (lesson 2; the format is in CONVENTIONS.md).
        #[arg(long, value_name = "FILE")]
        scene: Option<PathBuf>,
        /// Image size of the renders, e.g. 640x480 (each side 1 to 8192).
        #[arg(long, value_name = "WxH", value_parser = parse_size)]
        size: Option<(u32, u32)>,
        /// Draw the lesson's picture with your functions from learner/, beside the reference's
        /// [default output: out/<lesson>-mine].
        #[arg(long)]
        mine: bool,
    },
    /// Print a lesson's explanation: summary, formulas, steps and what to look at.
    Explain {
        /// A lesson by id, number or name.
        lesson: String,
    },
    /// Run a lesson's checkpoints (or `all`), each pass or fail with expected and actual values.
    Check {
        /// A lesson by id, number or name, or `all`.
        lesson: String,
        /// Check your own functions in learner/ instead of the tutor's.
        #[arg(long)]
        mine: bool,
    },
    /// What to do next in a lesson's exercise: how to start, or what your first failing check
    /// means.
    Hint {
        /// A lesson by id, number or name.
        lesson: String,
    },
    /// Render one whole frame of the GAMES101 Assignment 3 scene with one shader.
    Render {
        /// The fragment shader.
        #[arg(long, value_enum)]
        shader: Shader,
        /// The scene and constants (the assignment's is the one there is).
        #[arg(long, value_enum, default_value = "games101")]
        preset: Preset,
        /// The model [default: DATA/spot_triangulated_good.obj, else assets/sphere.obj].
        #[arg(long, value_name = "OBJ")]
        model: Option<PathBuf>,
        /// The colour texture of the texture shader [default: DATA/spot_texture.png].
        #[arg(long, value_name = "IMG")]
        texture: Option<PathBuf>,
        /// The height map of bump and displacement [default: DATA/hmap.jpg].
        #[arg(long, value_name = "IMG")]
        height_map: Option<PathBuf>,
        /// A folder with the assignment's files [default: $TUTOR_GAMES101_DIR].
        #[arg(long, value_name = "DIR")]
        data: Option<PathBuf>,
        /// The model's rotation about y, in degrees.
        #[arg(long, default_value_t = 140.0, allow_negative_numbers = true)]
        angle: f32,
        /// How attributes are interpolated; the course's reference images are naive.
        #[arg(long, value_enum, default_value = "correct")]
        interp: Interp,
        /// Image size.
        #[arg(long, value_name = "WxH", value_parser = parse_size, default_value = "700x700")]
        size: (u32, u32),
        /// The PNG to write.
        #[arg(short, long, value_name = "OUT.png")]
        out: PathBuf,
    },
    /// Rasterize your own clip-space triangles (JSON, see CONVENTIONS.md) into .npy buffers and
    /// annotated images.
    Raster {
        /// The scene file.
        scene: PathBuf,
        /// Output folder.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
    /// Compare two images: PSNR, the share of pixels within a tolerance, the largest difference,
    /// and a heat map of where they differ.
    Diff(tutor::diff_cmd::DiffArgs),
    /// Check your own versions of a lesson's functions (in learner/) every time you save one.
    Watch(tutor::watch::WatchArgs),
}

/// The scene presets of `tutor render`.
#[derive(Clone, Copy, clap::ValueEnum)]
enum Preset {
    /// GAMES101 Assignment 3: Spot, its camera, lights and constants.
    Games101,
}

/// `--interp`.
#[derive(Clone, Copy, clap::ValueEnum)]
enum Interp {
    /// Perspective-correct (divide by w).
    Correct,
    /// Screen-space weights, as the course's framework does.
    Naive,
}

/// Prints a line to stdout; when stdout is closed (`tutor list | head`), stops quietly
/// instead of panicking on the broken pipe.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if writeln!(std::io::stdout(), $($arg)*).is_err() {
            std::process::exit(0);
        }
    }};
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("'{s}' is not WxH; write e.g. 640x480"))?;
    let side = |t: &str| t.trim().parse::<u32>().map_err(|_| format!("'{s}' is not WxH; write e.g. 640x480"));
    check_size((side(w)?, side(h)?)).map_err(|e| e.to_string())
}

fn lesson(key: &str) -> anyhow::Result<&'static dyn Lesson> {
    lessons::find(key).ok_or_else(|| anyhow::anyhow!(lessons::unknown_lesson_message(key)))
}

fn selection(key: &str) -> anyhow::Result<Vec<&'static dyn Lesson>> {
    if key == "all" {
        Ok(lessons::all())
    } else {
        Ok(vec![lesson(key)?])
    }
}

fn run(key: &str, out: Option<PathBuf>, ctx: RunContext, mine: bool) -> anyhow::Result<()> {
    let chosen = selection(key)?;
    let many = chosen.len() > 1;
    // Every lesson runs before anything is written, then all their files are written at once
    // (all or nothing): a lesson that fails leaves the output folders as they were.
    let mut outputs = tutor::output_set::OutputSet::new();
    let mut finished = Vec::new();
    for l in chosen {
        let name = if mine { format!("{}-mine", l.id()) } else { l.id().to_string() };
        let dir = match &out {
            Some(d) if many => d.join(&name),
            Some(d) => d.clone(),
            None => PathBuf::from("out").join(&name),
        };
        if mine {
            say!("{}", report::explanation_text_with(l, &learn_cmd::MINE_LOOK_FOR.map(String::from)));
        } else {
            say!("{}", report::explanation_text(l));
        }
        let started = std::time::Instant::now();
        let result = if mine { learn_cmd::run_mine(l, &ctx) } else { l.run(&ctx) }
            .with_context(|| format!("{} could not run", l.id()))?;
        let files = report::lesson_files(&dir, l, &result);
        let written: Vec<PathBuf> = files.iter().map(|(p, _)| p.clone()).collect();
        files.into_iter().for_each(|(path, bytes)| outputs.add(path, bytes));
        finished.push((l, result, written, dir, started.elapsed()));
    }
    outputs.commit()?;
    for (l, result, written, dir, elapsed) in finished {
        say!("{}", report::run_text(&result, &written));
        say!(
            "{} done in {:.2} s; open {}\n",
            l.id(),
            elapsed.as_secs_f64(),
            dir.join("index.html").display()
        );
    }
    Ok(())
}

fn check(key: &str, mine: bool) -> anyhow::Result<bool> {
    if mine {
        let mut all_pass = true;
        for l in selection(key)? {
            let report = learn_cmd::check_mine(l);
            all_pass &= report.state() == State::Passing;
            say!("{}", learn_cmd::check_text(l, &report));
            if report.state() != State::NotStarted {
                let dir = PathBuf::from("out").join(format!("{}-mine", l.id()));
                match learn_cmd::write_comparison(l, &dir) {
                    Ok(path) => say!("  picture: {} (yours | reference | difference)", path.display()),
                    Err(e) => say!("  picture: not written ({})", one_line(&e)),
                }
            }
            say!("");
        }
        return Ok(all_pass);
    }
    let (mut passed, mut failed) = (0, 0);
    for l in selection(key)? {
        say!("{}  {}", l.id(), l.title());
        let reference = Report::run(&l.exercise(), &Implementation::reference());
        let exercise = reference.results.iter().map(|(c, v)| {
            let o = match v {
                Verdict::Ran(o) => o.clone(),
                Verdict::Stopped(caught) => Outcome::check(false, "", "", caught.message(), ""),
            };
            (c.name, c.about, o)
        });
        for (name, about, o) in
            l.checkpoints().into_iter().map(|c| (c.name, c.about, (c.check)())).chain(exercise)
        {
            if o.passed {
                passed += 1;
                say!("  PASS  {}  ({}: {})", name, o.actual, about);
            } else {
                failed += 1;
                say!("  FAIL  {}  — {}", name, about);
                say!("        input:    {}", o.input);
                say!("        expected: {}", o.expected);
                say!("        actual:   {}", o.actual);
                say!("        hint:     {}", o.hint);
            }
        }
    }
    say!("{passed} passed, {failed} failed");
    Ok(failed == 0)
}

/// The error and its causes on one line, leaving out a cause its message already quotes.
fn one_line(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !line.contains(&text) {
            if !line.is_empty() {
                line.push_str(": ");
            }
            line.push_str(&text);
        }
    }
    line
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::List => {
            let titles: Vec<String> = lessons::all().iter().map(|l| l.title().to_string()).collect();
            let width = titles.iter().map(|t| t.chars().count()).max().unwrap_or(0);
            say!("{:<7}  {:<14} {:<width$}  yours (learner/)", "lesson", "name", "title");
            for (l, title) in lessons::all().into_iter().zip(&titles) {
                say!("{}  {:<14} {:<width$}  {}", l.id(), l.name(), title, learn_cmd::state_word(l));
            }
            say!("\n`tutor check lessonN --mine` checks your functions and updates the last column.");
            Ok(true)
        }
        Command::Run { lesson, out, model, texture, height_map, scene, size, mine } => {
            let ctx = RunContext { model, texture, height_map, scene, size, ..RunContext::default() };
            run(&lesson, out, ctx, mine).map(|_| true)
        }
        Command::Hint { lesson: key } => lesson(&key).map(|l| {
            say!("{}", learn_cmd::hint_text(l));
            true
        }),
        Command::Explain { lesson: key } => lesson(&key).map(|l| {
            say!("{}", report::explanation_text(l));
            true
        }),
        Command::Check { lesson, mine } => check(&lesson, mine),
        Command::Render {
            shader,
            preset: Preset::Games101,
            model,
            texture,
            height_map,
            data,
            angle,
            interp,
            size,
            out,
        } => {
            let frame = Frame {
                width: size.0,
                height: size.1,
                angle,
                interpolation: match interp {
                    Interp::Correct => Interpolation::PerspectiveCorrect,
                    Interp::Naive => Interpolation::Naive,
                },
            };
            let data = data.or_else(render_cmd::data_from_env);
            let args = RenderArgs { shader, model, texture, height_map, data, frame, out };
            render_cmd::run(&args).map(|summary| {
                for line in &summary.lines {
                    say!("{line}");
                }
                say!("wrote         {}", summary.out.display());
                true
            })
        }
        Command::Raster { scene, out } => tutor::raster_cmd::run(&scene, &out).map(|written| {
            for p in written {
                say!("wrote {}", p.display());
            }
            true
        }),
        Command::Diff(args) => tutor::diff_cmd::run(&args).map(|report| {
            report.lines.iter().for_each(|line| say!("{line}"));
            true
        }),
        Command::Watch(args) => tutor::watch::run(&args),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("error: {}", one_line(&e));
            ExitCode::FAILURE
        }
    }
}
