//! A streaming reader for the plain OBJ that large models are written in: `v`, `vt`, `vn` and
//! `f` lines (every corner of the same form), `o`/`g` groups, comments. It reads a line at a
//! time and builds the mesh as it goes, so a 1-million-triangle file never sits in memory
//! whole, and it makes exactly the mesh tobj makes of the same file (one vertex per distinct
//! `v/vt/vn` corner within a group, in order of first use; faces as fans).
//!
//! Anything else — a malformed line, an index out of range, a `v` with a w or a colour, lines
//! or points, a model over the budget — returns `None`, and [`Mesh::load`] reads the file the
//! careful way, whose errors name the line.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::io::BufRead;
use std::path::Path;

use glam::{Vec2, Vec3};

use crate::mesh::Mesh;

/// A corner's `v/vt/vn` indices, 0-based; `u32::MAX` when absent.
type Corner = [u32; 3];

const ABSENT: u32 = u32::MAX;

/// A multiply-and-rotate hash (FxHash's): the corners are small integers, and SipHash would
/// take a third of the load.
#[derive(Default)]
struct CornerHasher(u64);

impl Hasher for CornerHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&b| self.write_u64(b as u64));
    }
    fn write_u32(&mut self, n: u32) {
        self.write_u64(n as u64);
    }
    fn write_u64(&mut self, n: u64) {
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

/// What the reader has seen so far.
struct Reader {
    /// The file's `v`, `vt` and `vn` values.
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    normals: Vec<Vec3>,
    /// The mesh being built and, within the current group, each corner's vertex.
    mesh: Mesh,
    mesh_uvs: Vec<Vec2>,
    group: HashMap<Corner, u32, BuildHasherDefault<CornerHasher>>,
    /// Whether the corners carry a vt and a vn (the first corner decides; all must agree).
    form: Option<(bool, bool)>,
    /// The corners of the face being read.
    face: Vec<Corner>,
}

/// Reads `reader` as the plain OBJ above; `None` when the file needs the careful reader.
pub(crate) fn read(path: &Path, mut reader: impl BufRead, max_triangles: u64) -> Option<Mesh> {
    let mut r = Reader {
        positions: Vec::new(),
        uvs: Vec::new(),
        normals: Vec::new(),
        mesh: Mesh { path: path.to_path_buf(), ..Default::default() },
        mesh_uvs: Vec::new(),
        group: HashMap::default(),
        form: None,
        face: Vec::with_capacity(8),
    };
    let mut line = String::new();
    loop {
        line.clear();
        // Not UTF-8, or unreadable: the careful reader says which.
        if reader.read_line(&mut line).ok()? == 0 {
            break;
        }
        r.line(&line)?;
        if r.mesh.triangles.len() as u64 > max_triangles {
            return None;
        }
    }
    let (has_uvs, has_normals) = r.form?;
    let mut mesh = r.mesh;
    mesh.uvs = has_uvs.then_some(r.mesh_uvs);
    Some(crate::mesh::finish(mesh, has_normals))
}

impl Reader {
    /// One line; `None` to give up.
    fn line(&mut self, line: &str) -> Option<()> {
        // A trailing backslash continues a line in tobj; leave that to it.
        if line.trim_end().ends_with('\\') {
            return None;
        }
        let mut words = line.split_whitespace();
        let Some(tag) = words.next() else { return Some(()) };
        match tag {
            "v" => self.positions.push(Vec3::from_array(numbers(&mut words)?)),
            "vt" => {
                let [u, v] = numbers(&mut words)?;
                // tobj reads two and ignores a third (w).
                self.uvs.push(Vec2::new(u, v));
            }
            "vn" => self.normals.push(Vec3::from_array(numbers(&mut words)?)),
            "f" => self.face(words)?,
            // A new group: its corners are new vertices, as tobj makes them.
            "o" | "g" => self.group.clear(),
            "l" | "p" => return None,
            "usemtl" if words.next().is_none() => return None,
            // Comments, smoothing groups, materials and the rest draw nothing.
            _ => {}
        }
        Some(())
    }

    /// An `f` line: its corners resolved, then the fan (0, i, i + 1).
    fn face<'a>(&mut self, words: impl Iterator<Item = &'a str>) -> Option<()> {
        let counts = [self.positions.len(), self.uvs.len(), self.normals.len()];
        self.face.clear();
        for word in words {
            let corner = corner(word, counts)?;
            let form = (corner[1] != ABSENT, corner[2] != ABSENT);
            if *self.form.get_or_insert(form) != form {
                return None;
            }
            self.face.push(corner);
        }
        if self.face.len() < 3 {
            return None;
        }
        for i in 1..self.face.len() - 1 {
            let tri = [self.face[0], self.face[i], self.face[i + 1]].map(|c| self.vertex(c));
            self.mesh.triangles.push(tri);
        }
        Some(())
    }

    /// The vertex of `corner` in the current group, made on its first use.
    fn vertex(&mut self, corner: Corner) -> u32 {
        let Reader { positions, uvs, normals, mesh, mesh_uvs, group, .. } = self;
        let next = mesh.positions.len() as u32;
        let [v, vt, vn] = corner;
        *group.entry(corner).or_insert_with(|| {
            mesh.positions.push(positions[v as usize]);
            if vt != ABSENT {
                mesh_uvs.push(uvs[vt as usize]);
            }
            if vn != ABSENT {
                mesh.normals.push(normals[vn as usize]);
            }
            next
        })
    }
}

/// Exactly `N` finite numbers first on the line (more are allowed only for `vt`'s w, which
/// the caller asks two of).
fn numbers<'a, const N: usize>(words: &mut impl Iterator<Item = &'a str>) -> Option<[f32; N]> {
    let mut out = [0.0; N];
    for x in &mut out {
        *x = words.next()?.parse::<f32>().ok().filter(|x| x.is_finite())?;
    }
    // A `v` with a fourth number (w) or six (a colour) is tobj's to read.
    if N == 3 && words.next().is_some() {
        return None;
    }
    Some(out)
}

/// One face corner `v`, `v/vt`, `v//vn` or `v/vt/vn`, 1-based or negative (relative), as
/// 0-based indices checked against the `counts` of values read so far.
fn corner(word: &str, counts: [usize; 3]) -> Option<Corner> {
    let mut out = [ABSENT; 3];
    let mut parts = word.split('/');
    for (k, slot) in out.iter_mut().enumerate() {
        let Some(part) = parts.next() else { break };
        if part.is_empty() && k > 0 {
            continue;
        }
        let idx: i64 = part.parse().ok()?;
        let count = counts[k] as i64;
        let resolved = if idx < 0 { count + idx } else { idx - 1 };
        if idx == 0 || resolved < 0 || resolved >= count {
            return None;
        }
        *slot = resolved as u32;
    }
    if parts.next().is_some() {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The streaming reader's mesh and tobj's, field by field (bits of every number).
    fn same(a: &Mesh, b: &Mesh) -> bool {
        let v3 = |v: &[Vec3]| v.iter().map(|p| p.to_array().map(f32::to_bits)).collect::<Vec<_>>();
        let v2 = |v: &[Vec2]| v.iter().map(|p| p.to_array().map(f32::to_bits)).collect::<Vec<_>>();
        v3(&a.positions) == v3(&b.positions)
            && v3(&a.normals) == v3(&b.normals)
            && a.uvs.as_deref().map(v2) == b.uvs.as_deref().map(v2)
            && a.triangles == b.triangles
            && a.normals_computed == b.normals_computed
    }

    fn streamed(text: &str) -> Option<Mesh> {
        read(Path::new("t.obj"), text.as_bytes(), u64::MAX)
    }

    fn careful(text: &str) -> Mesh {
        Mesh::from_obj_bytes(Path::new("t.obj"), text.as_bytes()).unwrap()
    }

    #[test]
    fn the_streamed_mesh_of_every_committed_model_is_tobjs() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
        let mut read_here = 0;
        for name in ["sphere.obj", "cube.obj", "plane.obj", "torus.obj"] {
            let text = std::fs::read_to_string(root.join(name)).unwrap();
            if let Some(mesh) = streamed(&text) {
                assert!(same(&mesh, &careful(&text)), "{name}");
                read_here += 1;
            }
        }
        assert_eq!(read_here, 4, "every committed model is plain OBJ");
    }

    #[test]
    fn groups_quads_negative_indices_and_missing_normals_read_as_tobj_reads_them() {
        let cases = [
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nf -4/1 -3/2 -2/1\no b\nf 1/1 3/2 4/2\n",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\ng a\nf 1//1 2//1 3//1\ng b\nf 3//1 2//1 1//1\n",
            "# c\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 2 0\ns 1\nusemtl m\nf 1 2 3 4\nf 1 3 4\n",
        ];
        for text in cases {
            let mesh = streamed(text).unwrap_or_else(|| panic!("plain: {text}"));
            assert!(same(&mesh, &careful(text)), "{text}");
        }
    }

    #[test]
    fn anything_out_of_the_plain_subset_is_left_to_the_careful_reader() {
        for text in [
            "v 0 0 0 2\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2 3\n",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nf 1 2 3\n",
            "v 0 0 0\nv 1 0 0\nf 1 2\n",
            "v 0 0 nan\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
            "v 0 0 0\n",
        ] {
            assert!(streamed(text).is_none(), "{text}");
        }
        let over = "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 2 3\n";
        assert!(read(Path::new("t.obj"), over.as_bytes(), 1).is_none(), "over the budget");
    }
}
