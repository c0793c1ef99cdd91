//! `tutor render`: one whole frame with one shader, in the GAMES101 Assignment 3 scene.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;

use crate::games101::{render, Frame, Inputs, Shader};
use crate::lesson::check_size;
use crate::mesh::Mesh;
use crate::report::{png_bytes_rgb, write_atomic};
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

/// Loads the inputs, renders and writes the PNG.
pub fn run(args: &RenderArgs) -> anyhow::Result<RenderSummary> {
    let started = Instant::now();
    let loaded = load(&args.flags)?;
    let (shader, frame, model, mesh) = (args.flags.shader, args.flags.frame(), &loaded.model, &loaded.mesh);
    let load_time = started.elapsed();
    let rendered = render(shader, loaded.inputs(), &frame)?;
    let drawn = started.elapsed() - load_time;
    let img = rendered.framebuffer.to_image();
    write_atomic(&args.out, &png_bytes_rgb(&img)).with_context(|| "the image was not written")?;
    let s = &rendered.stats;
    let mut lines = vec![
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
    ];
    if s.skipped() > 0 || s.clipped > 0 {
        lines.push(format!(
            "triangles     {} skipped ({} non-finite, {} degenerate, {} behind the near plane), {} clipped",
            s.skipped(),
            s.non_finite,
            s.degenerate,
            s.behind_near,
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
