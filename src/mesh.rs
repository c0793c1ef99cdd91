//! Meshes loaded through tobj: positions, normals and uvs, one index per vertex. Normals are
//! computed when the file has none. The file is first checked line by line so that a malformed
//! OBJ gets an error naming its line.

use std::path::{Path, PathBuf};

use glam::{Vec2, Vec3};

use crate::error::{Result, TutorError};

/// A triangle mesh with one index per vertex (positions, normals and uvs share indices).
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// Where it was loaded from (for messages).
    pub path: PathBuf,
    /// Vertex positions in model space.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals in model space.
    pub normals: Vec<Vec3>,
    /// Texture coordinates, when the file has them.
    pub uvs: Option<Vec<Vec2>>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
    /// Whether `normals` were computed here (the file had none).
    pub normals_computed: bool,
}

impl Mesh {
    /// Loads an OBJ file. Faces are triangulated; missing normals are computed. A file over
    /// the budget ([`crate::budget`]) is refused before it is read.
    #[cfg(feature = "native")]
    pub fn load(path: &Path) -> Result<Mesh> {
        use crate::budget::{MAX_MODEL_BYTES, MAX_TRIANGLES};
        // A plain OBJ is read a line at a time (a large model never sits in memory whole);
        // anything else, or anything wrong, the careful way below, whose errors name the line.
        let within = std::fs::metadata(path).is_ok_and(|m| m.len() <= MAX_MODEL_BYTES);
        if let Some(file) = within.then(|| std::fs::File::open(path).ok()).flatten() {
            let reader = std::io::BufReader::with_capacity(1 << 16, file);
            if let Some(mesh) = crate::mesh_stream::read(path, reader, MAX_TRIANGLES) {
                return Ok(mesh);
            }
        }
        let bytes = crate::budget::read_within(path, crate::budget::MAX_MODEL_BYTES, "budget-kind-model")?;
        Mesh::from_obj_bytes(path, &bytes)
    }

    /// Parses OBJ `bytes` in memory (as if read from `path`, which only names it in errors).
    /// A model of more triangles than the budget is refused before tobj parses it.
    pub fn from_obj_bytes(path: &Path, bytes: &[u8]) -> Result<Mesh> {
        let text = std::str::from_utf8(bytes).map_err(|e| TutorError::Obj {
            path: path.to_path_buf(),
            line: Some(bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1),
            what: "not UTF-8 text; an OBJ model is a text file".into(),
        })?;
        let triangles = check_obj_text(path, text)?;
        crate::budget::check_triangles(path, triangles)?;
        // Lines (l) and points (p) are checked like faces, then left out: tobj would add their
        // corners to the triangle list.
        let is_element = |line: &str| matches!(line.split_whitespace().next(), Some("l" | "p"));
        let faces_only: String;
        let text = if text.lines().any(is_element) {
            faces_only = text.lines().filter(|l| !is_element(l)).collect::<Vec<_>>().join("\n");
            faces_only.as_str()
        } else {
            text
        };
        let options = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
        let (models, _) =
            tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| Ok((Vec::new(), Default::default())))
                .map_err(|e| TutorError::Obj { path: path.to_path_buf(), line: None, what: e.to_string() })?;
        let mut mesh = Mesh { path: path.to_path_buf(), ..Default::default() };
        let mut has_normals = true;
        let mut has_uvs = true;
        for model in &models {
            let m = &model.mesh;
            let base = mesh.positions.len() as u32;
            let n = m.positions.len() / 3;
            mesh.positions.extend(m.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
            has_normals &= m.normals.len() == m.positions.len();
            has_uvs &= m.texcoords.len() / 2 == n;
            if has_normals {
                mesh.normals.extend(m.normals.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
            }
            let uvs = mesh.uvs.get_or_insert_with(Vec::new);
            if has_uvs {
                uvs.extend(m.texcoords.chunks_exact(2).map(|t| Vec2::new(t[0], t[1])));
            }
            mesh.triangles.extend(m.indices.chunks_exact(3).map(|t| [base + t[0], base + t[1], base + t[2]]));
        }
        if mesh.triangles.is_empty() {
            return Err(TutorError::Obj {
                path: path.to_path_buf(),
                line: None,
                what: crate::t!("obj-no-faces"),
            });
        }
        if !has_uvs {
            mesh.uvs = None;
        }
        Ok(finish(mesh, has_normals))
    }

    /// The uvs, or an error saying that `lesson` needs them.
    pub fn require_uvs(&self, lesson: &str) -> Result<&[Vec2]> {
        self.uvs.as_deref().ok_or_else(|| TutorError::Missing {
            path: self.path.clone(),
            what: crate::t!("obj-no-uvs"),
            hint: crate::t!("obj-no-uvs-hint", lesson = lesson),
        })
    }

    /// The centre and radius of the bounding sphere of the box of all positions.
    pub fn bounds(&self) -> (Vec3, f32) {
        let min = self.positions.iter().fold(Vec3::splat(f32::INFINITY), |a, &p| a.min(p));
        let max = self.positions.iter().fold(Vec3::splat(f32::NEG_INFINITY), |a, &p| a.max(p));
        ((min + max) / 2.0, (max - min).length() / 2.0)
    }

    /// The three vertex indices of triangle `t` as `usize`.
    pub fn triangle(&self, t: usize) -> [usize; 3] {
        self.triangles[t].map(|i| i as usize)
    }
}

/// The normals of a loaded mesh: the file's normalized when `has_normals`, else computed.
pub(crate) fn finish(mut mesh: Mesh, has_normals: bool) -> Mesh {
    if !has_normals {
        mesh.normals = compute_normals(&mesh.positions, &mesh.triangles);
        mesh.normals_computed = true;
    } else {
        for n in &mut mesh.normals {
            *n = n.normalize_or_zero();
        }
    }
    mesh
}

/// Area-weighted vertex normals: the sum of the (unnormalized) face normals around a vertex.
pub fn compute_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut normals = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let face = (b - a).cross(c - a);
        for &i in t {
            normals[i as usize] += face;
        }
    }
    normals.iter().map(|n| n.normalize_or(Vec3::Y)).collect()
}

/// Checks each `v`, `vt`, `vn` and `f` line: numbers that parse and are finite, face indices in
/// range. tobj's own errors name no line; these do. Returns the number of triangles the faces
/// make (a face of n corners makes n − 2).
fn check_obj_text(path: &Path, text: &str) -> Result<u64> {
    let (mut nv, mut nvt, mut nvn) = (0i64, 0i64, 0i64);
    let mut triangles = 0u64;
    let err =
        |line: usize, what: String| TutorError::Obj { path: path.to_path_buf(), line: Some(line), what };
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let mut words = raw.split_whitespace();
        let Some(tag) = words.next() else { continue };
        let rest: Vec<&str> = words.collect();
        let (need, counter) = match tag {
            "v" => (3, &mut nv),
            "vt" => (1, &mut nvt),
            "vn" => (3, &mut nvn),
            "f" | "l" | "p" => {
                let least = match tag {
                    "f" => 3,
                    "l" => 2,
                    _ => 1,
                };
                if rest.len() < least {
                    let key = if tag == "f" { "obj-face-too-short" } else { "obj-element-too-short" };
                    return Err(err(line, crate::t!(key, least = least, found = rest.len())));
                }
                for corner in &rest {
                    for (k, (index, count)) in corner.split('/').zip([nv, nvt, nvn]).enumerate() {
                        if index.is_empty() && k > 0 {
                            continue;
                        }
                        let Ok(idx) = index.parse::<i64>() else {
                            return Err(err(line, crate::t!("obj-index-not-a-number", corner = corner)));
                        };
                        let resolved = if idx < 0 { count + idx + 1 } else { idx };
                        if idx == 0 || resolved < 1 || resolved > count {
                            let kind = ["v", "vt", "vn"][k];
                            return Err(err(
                                line,
                                crate::t!(
                                    "obj-index-out-of-range",
                                    idx = idx,
                                    kind = kind,
                                    resolved = resolved,
                                    count = count
                                ),
                            ));
                        }
                    }
                }
                if tag == "f" {
                    triangles += rest.len() as u64 - 2;
                }
                continue;
            }
            _ => continue,
        };
        if rest.len() < need {
            return Err(err(
                line,
                crate::t!("obj-too-few-numbers", tag = tag, need = need, found = rest.len()),
            ));
        }
        for word in rest.iter().take(if tag == "vt" { 2.min(rest.len()) } else { 3 }) {
            match word.parse::<f32>() {
                Ok(x) if x.is_finite() => {}
                Ok(_) => return Err(err(line, crate::t!("obj-non-finite", tag = tag, word = word))),
                Err(_) => return Err(err(line, crate::t!("obj-not-a-number", tag = tag, word = word))),
            }
        }
        *counter += 1;
    }
    Ok(triangles)
}
