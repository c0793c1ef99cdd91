//! `tutor render`: one whole frame with one shader, in the GAMES101 Assignment 3 scene.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;

use crate::games101::{render_image_threads, render_into_with, Frame, Inputs, Rendered, Shader};
use crate::learner::{Functions, Mine};
use crate::lesson::{check_sides, check_size};
use crate::mesh::Mesh;
use crate::practice::within;
use crate::report::{png_bytes_rgb, write_atomic};
use crate::stages::Stage;
use crate::texture::Texture;
use crate::varyings::Interpolation;

/// The files of the assignment inside a GAMES101 data folder.
pub const SPOT_MODEL: &str = "spot_triangulated_good.obj";
/// The colour texture.
pub const SPOT_TEXTURE: &str = "spot_texture.png";
/// The height map.
pub const SPOT_HEIGHT_MAP: &str = "hmap.jpg";

/// The scene presets of `tutor render`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum Preset {
    /// GAMES101 Assignment 3: Spot, its camera, lights and constants.
    Games101,
}

/// `--interp`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum Interp {
    /// Perspective-correct (divide by w).
    Correct,
    /// Screen-space weights, as the course's framework does.
    Naive,
}

/// Parses a lesson's `--size WxH`: each side 1 to 8192, within the lessons' pixel budget
/// ([`check_size`]).
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    parse_size_with(s, check_size)
}

/// Parses the `--size WxH` of a frame (`tutor render`, `tutor trace`): each side 1 to 8192. The
/// commands check the frame budget ([`check_frame_size`]) before they read anything, so that
/// the refusal is their own one-line error.
pub fn parse_frame_size(s: &str) -> Result<(u32, u32), String> {
    parse_size_with(s, |size| check_sides(size).map(|()| size))
}

/// Checks the size of a frame: each side 1 to 8192 and at most
/// [`crate::budget::MAX_FRAME_PIXELS`] (7680×4320) in all.
pub fn check_frame_size(size: (u32, u32)) -> crate::Result<(u32, u32)> {
    check_sides(size)?;
    crate::budget::check_frame_pixels(size.0, size.1, &crate::t!("budget-smaller-frame"))?;
    Ok(size)
}

fn parse_size_with(
    s: &str,
    check: fn((u32, u32)) -> crate::Result<(u32, u32)>,
) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| crate::t!("error-size", value = s))?;
    let side = |t: &str| t.trim().parse::<u32>().map_err(|_| crate::t!("error-size", value = s));
    check((side(w)?, side(h)?)).map_err(|e| e.to_string())
}

/// The flags that say which frame to draw, shared by `tutor render` and `tutor trace` so that
/// a trace is always of the frame the same flags render.
#[derive(Clone, Debug, clap::Args)]
pub struct RenderFlags {
    /// The fragment shader.
    #[arg(long, value_enum)]
    pub shader: Shader,
    /// The scene and constants (the assignment's is the one there is).
    #[arg(long, value_enum, default_value = "games101")]
    pub preset: Preset,
    /// The model [default: DATA/spot_triangulated_good.obj, else assets/sphere.obj].
    #[arg(long, value_name = "OBJ")]
    pub model: Option<PathBuf>,
    /// The colour texture of the texture shader [default: DATA/spot_texture.png].
    #[arg(long, value_name = "IMG")]
    pub texture: Option<PathBuf>,
    /// The height map of bump and displacement [default: DATA/hmap.jpg].
    #[arg(long, value_name = "IMG")]
    pub height_map: Option<PathBuf>,
    /// A folder with the assignment's files [default: $TUTOR_GAMES101_DIR].
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// The model's rotation about y, in degrees.
    #[arg(long, default_value_t = 140.0, allow_negative_numbers = true)]
    pub angle: f32,
    /// How attributes are interpolated; the course's reference images are naive.
    #[arg(long, value_enum, default_value = "correct")]
    pub interp: Interp,
    /// Image size.
    #[arg(long, value_name = "WxH", value_parser = parse_frame_size, default_value = "700x700")]
    pub size: (u32, u32),
}

impl RenderFlags {
    /// The frame: size, angle, interpolation.
    pub fn frame(&self) -> Frame {
        Frame {
            width: self.size.0,
            height: self.size.1,
            angle: self.angle,
            interpolation: match self.interp {
                Interp::Correct => Interpolation::PerspectiveCorrect,
                Interp::Naive => Interpolation::Naive,
            },
            ..Frame::default()
        }
    }

    /// `--data`, else `$TUTOR_GAMES101_DIR`.
    pub fn data_dir(&self) -> Option<PathBuf> {
        self.data.clone().or_else(data_from_env)
    }
}

/// What to render.
#[derive(Clone, Debug, clap::Args)]
pub struct RenderArgs {
    /// Which frame.
    #[command(flatten)]
    pub flags: RenderFlags,
    /// The PNG to write.
    #[arg(short, long, value_name = "OUT.png")]
    pub out: PathBuf,
    /// Draw the frame through your own stages from learner/ (the reference's where you have
    /// not written one yet).
    #[arg(long)]
    pub mine: bool,
    /// Threads to draw with [default: $TUTOR_THREADS, else every core]; the image is the same
    /// for every number. (`--mine` draws on one.)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
}

/// `--threads N` if given, else [`crate::raster::default_threads`].
pub fn threads(flag: Option<u16>) -> usize {
    flag.map_or_else(crate::raster::default_threads, usize::from)
}

/// The files a frame reads, loaded.
pub struct Loaded {
    /// The model's path.
    pub model: PathBuf,
    /// The model.
    pub mesh: Mesh,
    /// The colour texture, for the texture shader.
    pub texture: Option<Texture>,
    /// The height map, for bump and displacement.
    pub height_map: Option<Texture>,
}

impl Loaded {
    /// The inputs of [`crate::games101::render`].
    pub fn inputs(&self) -> Inputs<'_> {
        Inputs { mesh: &self.mesh, texture: self.texture.as_ref(), height_map: self.height_map.as_ref() }
    }
}

/// Loads the model and the textures the shader of `flags` needs: the given files, else the
/// data folder's, else the tutor's own assets.
pub fn load(flags: &RenderFlags) -> anyhow::Result<Loaded> {
    let data = flags.data_dir();
    let model = pick(&flags.model, &data, SPOT_MODEL, "sphere.obj");
    let mesh = load_file(&model, crate::assets::mesh_in, Mesh::load)?;
    let load = |p: PathBuf| load_file(&p, crate::assets::texture_in, Texture::load);
    let texture = match flags.shader {
        Shader::Texture => Some(load(pick(&flags.texture, &data, SPOT_TEXTURE, "bricks.png"))?),
        _ => None,
    };
    let height_map = match flags.shader {
        Shader::Bump | Shader::Displacement => {
            Some(load(pick(&flags.height_map, &data, SPOT_HEIGHT_MAP, "bricks_height.png"))?)
        }
        _ => None,
    };
    Ok(Loaded { model, mesh, texture, height_map })
}

/// What a render did, for the terminal.
#[derive(Clone, Debug)]
pub struct RenderSummary {
    /// The image written.
    pub out: PathBuf,
    /// One line per fact.
    pub lines: Vec<String>,
}

/// Loads `path` with `from_folder` when it is one of the tutor's assets (which falls back to
/// the embedded copy when the folder has no such file), else with `load`.
fn load_file<T>(
    path: &Path,
    from_folder: fn(&Path, &str) -> crate::Result<T>,
    load: fn(&Path) -> crate::Result<T>,
) -> crate::Result<T> {
    let assets = crate::lesson::assets_dir();
    match (path.parent(), path.file_name().and_then(|n| n.to_str())) {
        (Some(dir), Some(name)) if dir == assets => from_folder(dir, name),
        _ => load(path),
    }
}

fn pick(given: &Option<PathBuf>, data: &Option<PathBuf>, in_data: &str, asset: &str) -> PathBuf {
    given.clone().unwrap_or_else(|| match data {
        Some(d) => d.join(in_data),
        None => crate::lesson::assets_dir().join(asset),
    })
}

/// The one line `render --mine` and `trace --mine` say first: which stages were the learner's
/// and which the reference's.
pub fn stages_line(mine: &Mine) -> String {
    let name = |s: Stage| match s.tag() {
        Some(tag) => format!("{} ({tag})", s.function()),
        None => s.function().to_string(),
    };
    let theirs: Vec<String> = mine.theirs().iter().map(name).collect();
    let reference: Vec<String> = mine.theirs().complement().iter().map(name).collect();
    let not_compiling = std::env::var(crate::runner::NOT_COMPILING_VAR).unwrap_or_default();
    let broken = if not_compiling.is_empty() {
        String::new()
    } else {
        let files: Vec<String> = not_compiling
            .split(',')
            .filter_map(|n| n.parse().ok())
            .map(crate::runner::learner_file)
            .collect();
        format!(" {}", crate::t!("render-stages-broken", files = files.join(", ")))
    };
    let value = if theirs.is_empty() {
        crate::t!("render-stages-none", broken = broken)
    } else if reference.is_empty() {
        crate::t!("render-stages-all", yours = theirs.join(", "))
    } else {
        crate::t!(
            "render-stages-some",
            yours = theirs.join(", "),
            reference = reference.join(", "),
            broken = broken
        )
    };
    line("render-label-stages", value)
}

/// The learner's stages as written (each probed within `limit`).
pub fn written_within(functions: Functions, limit: Duration) -> anyhow::Result<Mine> {
    within(limit, move || Mine::written(functions)).map_err(|c| anyhow::anyhow!(c.message()))
}

/// Loads the inputs, renders with the reference's stages — or with the learner's `functions`
/// where they have written them, within `limit` — and writes the PNG.
pub fn run(
    args: &RenderArgs,
    functions: Option<Functions>,
    limit: Duration,
) -> anyhow::Result<RenderSummary> {
    let started = Instant::now();
    let size = args.flags.frame();
    check_frame_size((size.width, size.height))?;
    let loaded = load(&args.flags)?;
    let (shader, frame, model, mesh) = (args.flags.shader, args.flags.frame(), &loaded.model, &loaded.mesh);
    let load_time = started.elapsed();
    let mut lines = Vec::new();
    // Straight into the 8-bit image (11 bytes a pixel), the same bits as the float frame's.
    let rendered = match functions {
        None => render_image_threads(shader, loaded.inputs(), &frame, threads(args.threads))?,
        Some(functions) => {
            let mine = written_within(functions, limit)?;
            lines.push(stages_line(&mine));
            let owned = (mesh.clone(), loaded.texture.clone(), loaded.height_map.clone());
            let job = move || {
                let inputs =
                    Inputs { mesh: &owned.0, texture: owned.1.as_ref(), height_map: owned.2.as_ref() };
                let mut rendered = Rendered::<[u8; 3]>::empty();
                render_into_with(&mine, shader, inputs, &frame, &mut rendered).map_err(|e| e.to_string())?;
                Ok::<_, String>(rendered)
            };
            match within(limit, job) {
                Ok(result) => result.map_err(|e| anyhow::anyhow!(e))?,
                Err(caught) => anyhow::bail!("{}", caught.message()),
            }
        }
    };
    let drawn = started.elapsed() - load_time;
    let (s, bad_normals) = (rendered.stats, rendered.bad_normals);
    let covered = rendered.framebuffer.covered_count();
    // The colour buffer becomes the image in place; depth and ids go before the PNG is made.
    let img = rendered.framebuffer.into_image();
    write_atomic(&args.out, &png_bytes_rgb(&img)).with_context(|| crate::t!("error-image-not-written"))?;
    let mode = frame.interpolation.described();
    lines.extend([
        line("render-label-shader", shader.name().to_string()),
        line(
            "render-label-model",
            crate::t!("render-model", path = model.display(), triangles = mesh.triangles.len()),
        ),
        line(
            "render-label-frame",
            crate::t!("render-frame", w = frame.width, h = frame.height, angle = frame.angle, mode = mode),
        ),
        line("render-label-covered", crate::t!("render-covered", pixels = covered)),
        line(
            "render-label-time",
            crate::t!(
                "render-time",
                load = format!("{:.1}", ms(load_time)),
                render = format!("{:.1}", ms(drawn))
            ),
        ),
    ]);
    if s.skipped() > 0 || s.clipped > 0 {
        lines.push(line(
            "render-label-triangles",
            crate::t!(
                "render-triangles",
                skipped = s.skipped(),
                non_finite = s.non_finite,
                degenerate = s.degenerate,
                behind = s.behind_near,
                beyond = s.beyond_far,
                outside = s.outside,
                clipped = s.clipped
            ),
        ));
    }
    if bad_normals > 0 {
        lines.push(line("render-label-warning", crate::t!("render-bad-normals", pixels = bad_normals)));
    }
    if covered == 0 {
        lines.push(line("render-label-warning", crate::t!("render-nothing-drawn")));
    }
    Ok(RenderSummary { out: args.out.clone(), lines })
}

/// A line of the summary: its label (the message `key`) padded to 14 columns, then `value`.
fn line(key: &str, value: String) -> String {
    format!("{}{value}", crate::i18n::pad(&crate::t!(key), 14))
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// The default data folder: `$TUTOR_GAMES101_DIR` when it is set.
pub fn data_from_env() -> Option<PathBuf> {
    std::env::var_os("TUTOR_GAMES101_DIR").map(PathBuf::from).filter(|p| Path::new(p).is_dir())
}
