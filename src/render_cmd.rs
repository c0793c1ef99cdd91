//! `tutor render`: one whole frame with one shader, in the GAMES101 Assignment 3 scene.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;

use crate::games101::{render, render_with, Frame, Inputs, Shader};
use crate::learner::{Functions, Mine};
use crate::lesson::check_size;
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

/// Parses `--size WxH` (each side 1 to 8192).
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("'{s}' is not WxH; write e.g. 640x480"))?;
    let side = |t: &str| t.trim().parse::<u32>().map_err(|_| format!("'{s}' is not WxH; write e.g. 640x480"));
    check_size((side(w)?, side(h)?)).map_err(|e| e.to_string())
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
    #[arg(long, value_name = "WxH", value_parser = parse_size, default_value = "700x700")]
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
            fit: None,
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
    let mesh = Mesh::load(&model)?;
    let load = |p: PathBuf| Texture::load(&p);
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
        format!(" ({} do not compile)", files.join(", "))
    };
    if theirs.is_empty() {
        format!("stages        none of yours yet{broken}: every stage is the reference's, so this is the reference image")
    } else if reference.is_empty() {
        format!("stages        every stage is yours: {}", theirs.join(", "))
    } else {
        format!(
            "stages        yours: {}; the reference's: {}{broken}",
            theirs.join(", "),
            reference.join(", ")
        )
    }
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
    crate::budget::check_pixels(size.width, size.height, "use a smaller --size")?;
    let loaded = load(&args.flags)?;
    let (shader, frame, model, mesh) = (args.flags.shader, args.flags.frame(), &loaded.model, &loaded.mesh);
    let load_time = started.elapsed();
    let mut lines = Vec::new();
    let rendered = match functions {
        None => render(shader, loaded.inputs(), &frame)?,
        Some(functions) => {
            let mine = written_within(functions, limit)?;
            lines.push(stages_line(&mine));
            let owned = (mesh.clone(), loaded.texture.clone(), loaded.height_map.clone());
            let job = move || {
                let inputs =
                    Inputs { mesh: &owned.0, texture: owned.1.as_ref(), height_map: owned.2.as_ref() };
                render_with(&mine, shader, inputs, &frame).map_err(|e| e.to_string())
            };
            match within(limit, job) {
                Ok(result) => result.map_err(|e| anyhow::anyhow!(e))?,
                Err(caught) => anyhow::bail!("{}", caught.message()),
            }
        }
    };
    let drawn = started.elapsed() - load_time;
    let img = rendered.framebuffer.to_image();
    write_atomic(&args.out, &png_bytes_rgb(&img)).with_context(|| "the image was not written")?;
    let s = &rendered.stats;
    lines.extend([
        format!("shader        {}", shader.name()),
        format!("model         {} ({} triangles)", model.display(), mesh.triangles.len()),
        format!(
            "frame         {}x{}, angle {}°, {} interpolation",
            frame.width,
            frame.height,
            frame.angle,
            match frame.interpolation {
                Interpolation::Naive => "naive",
                Interpolation::PerspectiveCorrect => "perspective-correct",
            }
        ),
        format!("covered       {} pixels", rendered.framebuffer.covered_count()),
        format!("time          load {:.1} ms, render {:.1} ms", ms(load_time), ms(drawn)),
    ]);
    if s.skipped() > 0 || s.clipped > 0 {
        lines.push(format!(
            "triangles     {} skipped ({} non-finite, {} degenerate, {} behind the near plane, {} beyond the far plane, {} outside the view volume), {} clipped",
            s.skipped(),
            s.non_finite,
            s.degenerate,
            s.behind_near,
            s.beyond_far,
            s.outside,
            s.clipped
        ));
    }
    if rendered.bad_normals > 0 {
        lines.push(format!(
            "warning       {} pixels had a zero or non-finite normal and were drawn black; check the model's vn lines",
            rendered.bad_normals
        ));
    }
    if rendered.framebuffer.covered_count() == 0 {
        lines.push(
            "warning       nothing was drawn: the model is outside the view (try another --angle or model)"
                .into(),
        );
    }
    Ok(RenderSummary { out: args.out.clone(), lines })
}

fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// The default data folder: `$TUTOR_GAMES101_DIR` when it is set.
pub fn data_from_env() -> Option<PathBuf> {
    std::env::var_os("TUTOR_GAMES101_DIR").map(PathBuf::from).filter(|p| Path::new(p).is_dir())
}
