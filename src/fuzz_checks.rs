//! What the fuzz targets in `fuzz/` run, here so that `cargo test` runs the same checks on
//! every input a fuzzer ever crashed (`tests/fuzz_regressions.rs`). Each function takes any
//! bytes, runs one path of the tutor in memory, and panics only when an invariant breaks: a
//! bad input must give an error or a skipped triangle, never a panic, and what is drawn must
//! be consistent (ids valid, counts ≤ triangles, depths in range).
//!
//! Inputs are bounded inside (image sizes, triangle counts), so that a run never needs much
//! memory or time.

use std::path::Path;

use glam::{Vec2, Vec3, Vec4};

use crate::framebuffer::Framebuffer;
use crate::games101::{self, Frame, Inputs, Shader};
use crate::mesh::Mesh;
use crate::raster::{self, prepare, ClipVertex, Cull, RasterSettings};
use crate::raster_cmd;
use crate::scene_file::SceneFile;
use crate::stages::{Reference, Stage, StageSet, Stages};
use crate::texture::Texture;
use crate::varyings::{Interpolation, Varyings};

/// The largest image a fuzz run draws.
const MAX_FUZZ_PIXELS: u64 = 96 * 96;

/// The largest image a fuzz run decodes.
const MAX_FUZZ_TEXELS: u64 = 1 << 20;

/// A 4×4 texture of distinct colours, for scenes and models that sample one.
fn small_texture() -> Texture {
    let texels = (0..16).map(|i| Vec4::new(i as f32 / 15.0, 1.0 - i as f32 / 15.0, 0.5, 1.0)).collect();
    Texture { width: 4, height: 4, texels }
}

/// Scene JSON → `tutor raster`'s buffers and files, in memory.
pub fn scene_raster(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(scene) = SceneFile::parse(Path::new("fuzz.json"), text) else { return };
    if scene.width as u64 * scene.height as u64 > MAX_FUZZ_PIXELS {
        return;
    }
    let texture = scene.texture.as_ref().map(|_| small_texture());
    let r = raster_cmd::rasterize(&scene, texture.as_ref());
    let n = scene.triangles.len();
    let pixels = scene.width as usize * scene.height as usize;
    assert_eq!((r.count.len(), r.id.len(), r.depth.len()), (pixels, pixels, pixels));
    assert_eq!((r.attr_persp.len(), r.attr_noperspective.len()), (pixels, pixels));
    assert_eq!(r.stats.triangles, n);
    assert!(r.stats.skipped() <= n && r.stats.clipped <= n);
    assert_eq!(r.skipped.len(), r.stats.skipped());
    for i in 0..pixels {
        let (id, count, depth) = (r.id[i], r.count[i], r.depth[i]);
        assert!((-1..n as i64).contains(&(id as i64)), "pixel {i}: id {id} of {n} triangles");
        assert!(count >= 0 && count as usize <= n, "pixel {i}: {count} fragments from {n} triangles");
        assert_eq!(id >= 0, count > 0, "pixel {i}: id {id} but {count} fragments");
        assert!((0.0..=1.0).contains(&depth), "pixel {i}: window depth {depth}");
        if id < 0 {
            assert_eq!(depth, 1.0);
        }
    }
    assert_eq!(r.count.iter().map(|&c| c as usize).sum::<usize>(), r.stats.fragments);
    assert_eq!(r.stats.shaded, r.covered());
    let files = raster_cmd::outputs(&r, texture.as_ref());
    assert!(files.iter().all(|(_, bytes)| !bytes.is_empty()));
}

/// OBJ bytes → mesh → one frame of the GAMES101 scene with a shader picked by the input.
pub fn obj_render(data: &[u8]) {
    let Ok(mesh) = Mesh::from_obj_bytes(Path::new("fuzz.obj"), data) else { return };
    assert!(!mesh.triangles.is_empty());
    assert_eq!(mesh.normals.len(), mesh.positions.len());
    let n = mesh.positions.len() as u32;
    assert!(mesh.triangles.iter().all(|t| t.iter().all(|&i| i < n)), "a face index out of range");
    if let Some(uvs) = &mesh.uvs {
        assert_eq!(uvs.len(), mesh.positions.len());
    }
    let texture = small_texture();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&texture) };
    let shader = Shader::ALL[data.len() % Shader::ALL.len()];
    let interpolation =
        if data.len() % 2 == 0 { Interpolation::Naive } else { Interpolation::PerspectiveCorrect };
    let frame = Frame { width: 48, height: 40, angle: (data.len() % 360) as f32, interpolation, fit: None };
    let Ok(rendered) = games101::render(shader, inputs, &frame) else {
        // Only a missing input may stop a render: uvs for the shaders that sample.
        assert!(shader.needs_uvs() && mesh.uvs.is_none(), "{} failed on a mesh it can draw", shader.name());
        return;
    };
    let fb = &rendered.framebuffer;
    let triangles = rendered.stats.triangles;
    assert!(rendered.stats.skipped() <= triangles && rendered.stats.clipped <= triangles);
    check_framebuffer(fb, triangles);
    let _ = fb.to_image();
}

/// Image bytes → texture → nearest and bilinear lookups, inside and outside [0, 1]².
pub fn image_texture(data: &[u8]) {
    let reader = image::ImageReader::new(std::io::Cursor::new(data)).with_guessed_format();
    let Ok(Ok((w, h))) = reader.map(|r| r.into_dimensions()) else { return };
    if w as u64 * h as u64 > MAX_FUZZ_TEXELS {
        return;
    }
    let Ok(texture) = Texture::from_bytes(Path::new("fuzz.png"), data) else { return };
    assert_eq!((texture.width, texture.height), (w, h));
    assert_eq!(texture.texels.len(), w as usize * h as usize);
    let special = [0.0, 1.0, 0.5, -0.0, -1.0, 2.0, 1e30, -1e30, f32::NAN, f32::INFINITY, f32::NEG_INFINITY];
    let in_unit = |c: Vec4| c.is_finite() && c.cmpge(Vec4::ZERO).all() && c.cmple(Vec4::ONE).all();
    for &u in &special {
        for &v in &special {
            let uv = Vec2::new(u, v);
            let (col, row) = Reference.texel_index(uv, w, h);
            assert!(col < w && row < h, "texel ({col}, {row}) outside {w}×{h} at uv {uv}");
            assert!(in_unit(texture.nearest(uv)), "nearest at {uv}");
            assert!(in_unit(texture.bilinear(uv)), "bilinear at {uv}: {}", texture.bilinear(uv));
        }
    }
}

/// The reference stages except coverage, so that a draw scans with the readable (2.1)–(2.3)
/// one centre at a time and must cover exactly the pixels of the vectorized scan.
struct ReadableCoverage;

impl Stages for ReadableCoverage {
    fn reference_stages(&self) -> StageSet {
        StageSet::ALL.and(StageSet::EMPTY.with(Stage::Inside).with(Stage::Barycentric).complement())
    }
}

/// Reads a float from the input, mostly the values that break renderers.
fn value(bytes: &mut impl Iterator<Item = u8>) -> f32 {
    let mut next = || bytes.next().unwrap_or(0);
    match next() % 18 {
        0 => 0.0,
        1 => -0.0,
        2 => 1.0,
        3 => -1.0,
        4 => 0.5,
        5 => f32::NAN,
        6 => f32::INFINITY,
        7 => f32::NEG_INFINITY,
        8 => 1e30,
        9 => -1e30,
        10 => f32::MAX,
        11 => f32::MIN_POSITIVE,
        12 => 1e-30,
        13 => 1e-45,
        14 | 15 => (next() as i8) as f32 / 16.0,
        _ => f32::from_le_bytes([next(), next(), next(), next()]),
    }
}

/// The image size, the settings and the triangles that [`clip_draw`] reads from `data`.
pub fn clip_input(data: &[u8]) -> (u32, u32, RasterSettings, Vec<[ClipVertex; 3]>) {
    let mut bytes = data.iter().copied();
    let mut next = || bytes.next().unwrap_or(0);
    let (width, height) = (1 + next() as u32 % 40, 1 + next() as u32 % 40);
    let mode = next();
    let settings = RasterSettings {
        interpolation: if mode & 1 == 0 { Interpolation::Naive } else { Interpolation::PerspectiveCorrect },
        cull: if mode & 2 == 0 { Cull::None } else { Cull::Back },
    };
    let mut bytes = data.iter().copied().skip(3).peekable();
    let mut triangles = Vec::new();
    while bytes.peek().is_some() && triangles.len() < 64 {
        let k = triangles.len() as f32;
        let tri: [ClipVertex; 3] = std::array::from_fn(|v| {
            let p_clip =
                Vec4::new(value(&mut bytes), value(&mut bytes), value(&mut bytes), value(&mut bytes));
            let attr = Vec4::new(k, v as f32, 1.0, 0.0);
            ClipVertex { p_clip, varyings: Varyings { attr, ..Default::default() } }
        });
        triangles.push(tri);
    }
    (width, height, settings, triangles)
}

/// Clip-space triangles from the input (NaN, ±∞, w ≤ 0, 1e30 …) → the draw, with its
/// invariants checked: no panic, per-pixel counts ≤ triangles, ids valid, depths in range,
/// the vectorized scan equal to the readable one.
pub fn clip_draw(data: &[u8]) {
    let (width, height, settings, triangles) = clip_input(data);
    let n = triangles.len();
    let mut fb = Framebuffer::new(width, height);
    let stats = raster::draw(&Reference, &mut fb, triangles.iter().copied(), &settings, |frag| {
        // Their sum is 1 to rounding on ordinary triangles (tests/properties.rs); on a sliver
        // out to the guard band, f32 edge functions lose that, but never finiteness.
        let b = frag.bary_screen;
        assert!(b.is_finite() && b.cmpge(Vec3::ZERO).all(), "screen weights {b}");
        assert!(frag.bary.is_finite(), "weights {}", frag.bary);
        Vec3::ONE
    });
    assert_eq!(stats.triangles, n);
    assert!(stats.skipped() <= n && stats.clipped <= n);
    assert_eq!(stats.shaded, fb.covered_count());
    check_framebuffer(&fb, n);
    // Fragments per pixel, without the depth test: one triangle covers a pixel at most once,
    // however many pieces clipping cut it into.
    let mut count = vec![0usize; fb.id.len()];
    for tri in &triangles {
        if let Ok((pieces, _)) = prepare(tri, width, height, settings.cull) {
            let mut mine = vec![false; fb.id.len()];
            for piece in &pieces {
                piece.screen.for_each_covered(width, height, |x, y, _| {
                    let i = fb.index(x, y);
                    assert!(!mine[i], "pixel ({x}, {y}) covered twice by one triangle's pieces");
                    mine[i] = true;
                    count[i] += 1;
                });
            }
        }
    }
    assert_eq!(count.iter().sum::<usize>(), stats.fragments);
    for (i, &c) in count.iter().enumerate() {
        assert!(c <= n, "pixel {i}: {c} fragments from {n} triangles");
        assert_eq!(c > 0, fb.id[i] >= 0, "pixel {i}: {c} fragments but id {}", fb.id[i]);
    }
    let mut readable = Framebuffer::new(width, height);
    raster::draw(&ReadableCoverage, &mut readable, triangles.iter().copied(), &settings, |_| Vec3::ONE);
    assert_eq!(readable.id, fb.id, "the readable coverage test disagrees with the vectorized scan");
}

/// Ids in −1..triangles, depth NDC z in [−1, 1] (to rounding) where covered and +∞ elsewhere.
fn check_framebuffer(fb: &Framebuffer, triangles: usize) {
    for (i, (&id, &z)) in fb.id.iter().zip(&fb.depth).enumerate() {
        assert!((-1..triangles as i64).contains(&(id as i64)), "pixel {i}: id {id} of {triangles}");
        if id >= 0 {
            assert!(z.abs() <= 1.0 + 1e-5, "pixel {i}: NDC depth {z}");
        } else {
            assert_eq!(z, f32::INFINITY, "pixel {i}: depth {z} where nothing is drawn");
        }
    }
}
