//! The lesson's scene and renders: the model under one camera and two lights, a flat quad that
//! fills the image (for the close-ups), and the fragment shaders the figures compare.
//!
//! Every render goes through the shared rasterizer (`tutor::raster::draw`) with
//! perspective-correct interpolation, and every texture lookup through `tutor::texture`,
//! except [`nearest_without_v_flip`], the mistake written out here to show it.

use crate::stages::Reference;
use glam::{Mat4, Vec2, Vec3, Vec4};

use crate::framebuffer::Framebuffer;
use crate::mesh::Mesh;
use crate::pipeline::{fit_to_radius, triangles, vertex_stage, Camera, Matrices};
use crate::raster::{draw_capture, DrawStats, Fragment, PixelMap, RasterSettings};
use crate::shading::{blinn_phong, Light, Material};
use crate::texture::{Filter, Texture, OUT_OF_RANGE};
use crate::transform::{rotate_y, scale};

/// The model's turn about y, in degrees: GAMES101's 140°, which shows Spot from the side.
pub const ANGLE: f32 = 140.0;
/// The camera's distance from the model's centre (the model is scaled to radius 1).
pub const DISTANCE: f32 = 3.0;
/// The camera's height above the model's equator, in degrees: a little from above, so that a
/// flat model (assets/plane.obj) is not seen edge-on.
pub const ELEVATION: f32 = 20.0;
/// Two lights in view space (the eye at the origin, looking down −z): a key light up and to
/// the right of the camera and a weaker fill light on the left.
pub const LIGHTS: [Light; 2] = [
    Light { position: Vec3::new(2.5, 3.0, 0.5), intensity: Vec3::splat(20.0) },
    Light { position: Vec3::new(-3.0, 0.5, -1.0), intensity: Vec3::splat(5.0) },
];
/// Ambient intensity Ia (added once per light, as in the course).
pub const AMBIENT: Vec3 = Vec3::splat(1.0);
/// ka.
pub const KA: f32 = 0.06;
/// ks: the highlight is the lights' colour, white, wherever the texture is.
pub const KS: f32 = 0.45;
/// The specular exponent p.
pub const EXPONENT: f32 = 80.0;
/// kd of the untextured comparison render: a light grey.
pub const GREY: Vec3 = Vec3::splat(0.75);

/// The material with diffuse colour `kd` and the lesson's ka, ks and p.
pub fn material(kd: Vec3) -> Material {
    Material { ka: Vec3::splat(KA), kd, ks: Vec3::splat(KS), p: EXPONENT }
}

/// Blinn-Phong of the lesson's two lights at view-space `p` with unit normal `n` and diffuse
/// colour `kd` (the eye is the view-space origin).
pub fn shade(p: Vec3, n: Vec3, kd: Vec3) -> Vec3 {
    blinn_phong(&Reference, p, n, Vec3::ZERO, &LIGHTS, AMBIENT, &material(kd))
}

/// What a render's fragment shader outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Look {
    /// Blinn-Phong with the constant [`GREY`] as kd (lesson 4, no texture).
    PlainBlinnPhong,
    /// The texture colour alone, unlit: what the lookup returns.
    TextureOnly,
    /// (5.4) Blinn-Phong with kd = texture(u, v).
    TexturedBlinnPhong,
}

/// How (u, v) becomes a texel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lookup {
    /// The shared lookup of `tutor::texture` with this filter (the v flip included).
    Shared(Filter),
    /// Nearest with row = ⌊v·H⌋: the v flip forgotten (written here for illustration).
    NearestWithoutVFlip,
    /// Nearest with uv wrapped into [0, 1) instead of clamped ("repeat"), for comparison only.
    NearestRepeat,
    /// The course's `getColor`: no clamp, the flat index `row·W + col` ([`course_get_color`]);
    /// magenta ([`OUT_OF_RANGE`]) past the buffer.
    CourseGetColor,
}

/// The colour of `texture` at `uv` by `lookup`.
pub fn sample(texture: &Texture, uv: Vec2, lookup: Lookup) -> Vec3 {
    match lookup {
        Lookup::Shared(filter) => texture.sample(uv, filter).truncate(),
        Lookup::NearestWithoutVFlip => nearest_without_v_flip(texture, uv).truncate(),
        // Repeat keeps the fractional part: u = 1.25 reads as u = 0.25. Not tutor's convention.
        Lookup::NearestRepeat => texture.nearest(uv - uv.floor()).truncate(),
        Lookup::CourseGetColor => course_get_color(texture, uv).unwrap_or(OUT_OF_RANGE.truncate()),
    }
}

/// THE MISTAKE, for figure 5 only: the texel column as (5.1) but the row `⌊v·H⌋`, as if v ran
/// down the image like its rows. uv (0, 0) then reads the image's top-left texel.
pub fn nearest_without_v_flip(texture: &Texture, uv: Vec2) -> Vec4 {
    let u = uv.x.clamp(0.0, 1.0);
    let v = uv.y.clamp(0.0, 1.0);
    let col = (u * texture.width as f32).floor() as i64;
    // Wrong: should be (1 − v)·H, see (5.2).
    let row = (v * texture.height as f32).floor() as i64;
    texture.texel(col, row)
}

/// The matrices of the model view: the model centred, scaled so that its farthest vertex is 1
/// from the centre, turned by [`ANGLE`] about y, and seen from [`DISTANCE`] along +z with a
/// 45° field of view, [`ELEVATION`] degrees from above.
pub fn model_matrices(mesh: &Mesh, size: (u32, u32)) -> Matrices {
    let (centre, half_diagonal) = mesh.bounds();
    let farthest = mesh.positions.iter().map(|p| (*p - centre).length()).fold(0.0, f32::max);
    // fit_to_radius scales the box's half-diagonal to 1; rescale so the farthest vertex is at 1
    // (a sphere's box corners are empty, and the sphere would come out small).
    let k = if farthest > 0.0 { half_diagonal / farthest } else { 1.0 };
    let world_from_model = rotate_y(ANGLE) * scale(Vec3::splat(k)) * fit_to_radius(mesh, 1.0);
    let (sin, cos) = ELEVATION.to_radians().sin_cos();
    let camera = Camera::looking_at_origin(Vec3::new(0.0, sin, cos) * DISTANCE);
    Matrices::new(world_from_model, &camera, size.0 as f32 / size.1 as f32)
}

/// The distance that makes a quad [−1, 1]² at z = 0 exactly fill a square image at 45°.
pub fn quad_distance() -> f32 {
    1.0 / 22.5f32.to_radians().tan()
}

/// The matrices of the quad view: the quad faces the camera and fills a square image.
pub fn quad_matrices() -> Matrices {
    let camera = Camera::looking_at_origin(Vec3::new(0.0, 0.0, quad_distance()));
    Matrices::new(Mat4::IDENTITY, &camera, 1.0)
}

/// A square [−1, 1]² at z = 0 facing +z, with uv running from `uv_min` (bottom-left) to
/// `uv_max` (top-right): two triangles.
pub fn quad(uv_min: Vec2, uv_max: Vec2) -> Mesh {
    let corners = [Vec2::new(-1.0, -1.0), Vec2::new(1.0, -1.0), Vec2::new(1.0, 1.0), Vec2::new(-1.0, 1.0)];
    Mesh {
        path: "quad (built in the lesson)".into(),
        positions: corners.iter().map(|c| c.extend(0.0)).collect(),
        normals: vec![Vec3::Z; 4],
        uvs: Some(corners.iter().map(|c| uv_min + (uv_max - uv_min) * (*c + Vec2::ONE) / 2.0).collect()),
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        normals_computed: false,
    }
}

/// A finished render: the frame, the perspective-correct uv of each shaded pixel, and the
/// draw's counts.
pub struct Render {
    /// Colour, depth and triangle id.
    pub framebuffer: Framebuffer,
    /// The uv each drawn pixel's fragment looked up.
    pub uv: PixelMap<Vec2>,
    /// Triangle and fragment counts.
    pub stats: DrawStats,
}

/// Renders `mesh` under `m` with `look`, reading `texture` by `lookup` at the
/// perspective-correct uv.
pub fn render(
    mesh: &Mesh,
    m: &Matrices,
    size: (u32, u32),
    texture: &Texture,
    look: Look,
    lookup: Lookup,
) -> Render {
    let vertices = vertex_stage(mesh, m);
    let mut fb = Framebuffer::new(size.0, size.1);
    // The default settings interpolate perspective-correctly, (3.2) of lesson 3.
    let settings = RasterSettings::default();
    let tris = triangles(mesh, &vertices);
    let (stats, uv) = draw_capture(&Reference, &mut fb, tris, &settings, |frag: &Fragment| {
        let uv = frag.varyings.uv;
        let n = frag.varyings.normal.normalize_or_zero();
        let p = frag.varyings.p_view;
        let colour = match look {
            Look::PlainBlinnPhong => shade(p, n, GREY),
            Look::TextureOnly => sample(texture, uv, lookup),
            Look::TexturedBlinnPhong => {
                // (5.4) kd = texture(u, v): the texture replaces only the diffuse colour.
                let kd = sample(texture, uv, lookup);
                shade(p, n, kd)
            }
        };
        (colour, Some(uv))
    });
    Render { framebuffer: fb, uv, stats }
}

/// The lesson's textured model: Blinn-Phong with kd from `texture` at the perspective-correct
/// uv, filtered by `filter`, no overlays (the golden image of `tests/lesson5.rs`).
pub fn render_textured(mesh: &Mesh, texture: &Texture, size: (u32, u32), filter: Filter) -> Framebuffer {
    let m = model_matrices(mesh, size);
    render(mesh, &m, size, texture, Look::TexturedBlinnPhong, Lookup::Shared(filter)).framebuffer
}

/// The unlit quad showing `texture` over `uv_min`..`uv_max` in a `side`×`side` image.
pub fn render_quad(texture: &Texture, uv_min: Vec2, uv_max: Vec2, side: u32, lookup: Lookup) -> Render {
    let mesh = quad(uv_min, uv_max);
    render(&mesh, &quad_matrices(), (side, side), texture, Look::TextureOnly, lookup)
}

/// Projects a model-space point to screen (x, y up, in pixels); `None` behind the camera.
pub fn project(m: &Matrices, size: (u32, u32), p_model: Vec3) -> Option<Vec2> {
    let p_clip = m.clip_from_model() * p_model.extend(1.0);
    if p_clip.w <= 0.0 {
        return None;
    }
    let p_ndc = p_clip.truncate() / p_clip.w;
    Some(crate::viewport::screen_from_ndc(p_ndc, size.0, size.1).truncate())
}

/// A texture from a function of (column, row), row 0 at the top: for checks and figures that
/// need texels they know.
pub fn texture_from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> Vec3) -> Texture {
    let texels =
        (0..height).flat_map(|j| (0..width).map(move |i| (i, j))).map(|(i, j)| f(i, j).extend(1.0)).collect();
    Texture { width, height, texels }
}

/// An 8-bit image of a texture's texels (rows top-down), for drawing it in uv space.
pub fn texture_image(texture: &Texture) -> image::RgbImage {
    image::RgbImage::from_fn(texture.width, texture.height, |i, j| {
        image::Rgb(crate::framebuffer::to_rgb8(texture.texel(i as i64, j as i64).truncate()))
    })
}

/// Where the course's `getColor(u, v)` reads, for one uv: its texel index and what it finds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CourseRead {
    /// Column and row as the course computes them: `u·W` and `(1 − v)·H`, truncated toward 0.
    pub col_row: (i64, i64),
    /// The flat index `row·W + col` into the texels, rows top-down.
    pub flat: i64,
    /// The texel (column, row) that index lands on, `None` past either end of the buffer.
    pub lands_on: Option<(i64, i64)>,
}

/// THE COURSE'S READ, for the out-of-range figure only: GAMES101's `Texture::getColor` does
/// `image_data.at<cv::Vec3b>((1 − v)·height, u·width)` — no clamp, and the float indices
/// truncated toward zero on their way to `int`. OpenCV stores the rows one after another, so
/// the read goes to the flat index `row·W + col`: a column past the right edge reads the next
/// row, a negative one the previous row, and an index outside [0, W·H) reads outside the
/// image's memory (undefined: another buffer's bytes, or a crash).
pub fn course_get_color_index(uv: Vec2, width: u32, height: u32) -> CourseRead {
    let (w, h) = (width as i64, height as i64);
    // `auto u_img = u * width; auto v_img = (1 - v) * height;` then at<>(v_img, u_img): to int.
    let col = (uv.x * width as f32) as i64;
    let row = ((1.0 - uv.y) * height as f32) as i64;
    let flat = row * w + col;
    let lands_on = (0..w * h).contains(&flat).then(|| (flat % w, flat / w));
    CourseRead { col_row: (col, row), flat, lands_on }
}

/// What the course's read returns at `uv`: the texel its flat index lands on, or `None` past
/// the buffer (see [`course_get_color_index`]).
pub fn course_get_color(texture: &Texture, uv: Vec2) -> Option<Vec3> {
    course_get_color_index(uv, texture.width, texture.height)
        .lands_on
        .map(|(i, j)| texture.texel(i, j).truncate())
}
