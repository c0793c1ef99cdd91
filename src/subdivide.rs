//! Midpoint subdivision and true displacement: split every triangle into four through its edge
//! midpoints (shared between the two triangles of an edge, so the mesh stays watertight), then
//! move every vertex along its normal by `kn·h(uv)`.
//!
//! Meshes with uv seams hold several vertices at one position (one per uv chart). They are
//! found by [`weld`]; [`Seams`] says whether such copies move together.

use std::collections::HashMap;

use glam::{Vec2, Vec3};

use crate::error::Result;
use crate::mesh::Mesh;

/// (7.1) and (7.3) A point moved along the unit normal `n` by `kn·h`: `p' = p + kn·n·h`.
#[inline]
pub fn displace_point(p: Vec3, n: Vec3, kn: f32, h: f32) -> Vec3 {
    p + kn * n * h
}

/// The mesh's edges (vertex index pairs, smaller index first) in the order a scan of the
/// triangles meets them: edges ab, bc, ca of triangle 0, then of triangle 1, … each once.
/// The k-th new vertex of [`subdivide`] is the midpoint of the k-th edge.
pub fn edges_in_order(mesh: &Mesh) -> Vec<[u32; 2]> {
    let mut seen = HashMap::with_capacity(mesh.triangles.len() * 2);
    let mut edges = Vec::with_capacity(mesh.triangles.len() * 3 / 2 + 1);
    for &[a, b, c] in &mesh.triangles {
        for (i, j) in [(a, b), (b, c), (c, a)] {
            let key = [i.min(j), i.max(j)];
            seen.entry(key).or_insert_with(|| {
                edges.push(key);
            });
        }
    }
    edges
}

/// (7.4) One level of midpoint subdivision: every edge gets one new vertex at its midpoint,
/// shared by the triangles on both sides, and every triangle becomes four with the same
/// winding. `V' = V + E`, `T' = 4T`. Normals are averaged and renormalized, uvs averaged.
pub fn subdivide(mesh: &Mesh) -> Mesh {
    let edges = edges_in_order(mesh);
    let v = mesh.positions.len();
    let mut out = mesh.clone();
    out.positions.reserve(edges.len());
    out.normals.reserve(edges.len());
    let mut midpoint = HashMap::with_capacity(edges.len());
    for (k, &[a, b]) in edges.iter().enumerate() {
        let (a, b) = (a as usize, b as usize);
        // (7.4) m = (v_a + v_b)/2, n_m = normalize(n_a + n_b), uv_m = (uv_a + uv_b)/2
        out.positions.push((mesh.positions[a] + mesh.positions[b]) * 0.5);
        out.normals.push((mesh.normals[a] + mesh.normals[b]).normalize_or(mesh.normals[a]));
        if let (Some(uv_in), Some(uv_out)) = (&mesh.uvs, &mut out.uvs) {
            uv_out.push((uv_in[a] + uv_in[b]) * 0.5);
        }
        midpoint.insert([a as u32, b as u32], (v + k) as u32);
    }
    let mid = |i: u32, j: u32| midpoint[&[i.min(j), i.max(j)]];
    out.triangles = Vec::with_capacity(mesh.triangles.len() * 4);
    for &[a, b, c] in &mesh.triangles {
        let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
        out.triangles.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
    }
    out
}

/// `levels` rounds of [`subdivide`].
pub fn subdivide_levels(mesh: &Mesh, levels: u32) -> Mesh {
    (0..levels).fold(mesh.clone(), |m, _| subdivide(&m))
}

/// The most levels (at most `max_levels`) that keep `triangles · 4^levels` within `budget`.
pub fn levels_within(triangles: usize, budget: usize, max_levels: u32) -> u32 {
    (0..=max_levels).rev().find(|&l| triangles.saturating_mul(4usize.pow(l)) <= budget).unwrap_or(0)
}

/// For every vertex, the index of the first vertex at the same position (to about 1e-6 of the
/// mesh's size): the copies that uv seams make share one id.
pub fn weld(positions: &[Vec3]) -> Vec<u32> {
    let extent = positions.iter().fold(0.0f32, |m, p| m.max(p.abs().max_element())).max(1e-30);
    let q = (1u32 << 20) as f32 / extent;
    let mut first = HashMap::with_capacity(positions.len());
    positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let key = (*p * q).round().to_array().map(|c| c as i64);
            *first.entry(key).or_insert(i as u32)
        })
        .collect()
}

/// How the edges of a mesh are shared.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EdgeSharing {
    /// Distinct edges.
    pub edges: usize,
    /// Edges used by exactly two triangles (all of them, on a watertight mesh).
    pub shared_by_two: usize,
    /// Edges used by one triangle only: holes or cracks.
    pub open: usize,
    /// Edges used by three or more triangles.
    pub over_shared: usize,
}

impl EdgeSharing {
    /// Whether every edge is shared by exactly two triangles.
    pub fn watertight(&self) -> bool {
        self.edges > 0 && self.open == 0 && self.over_shared == 0
    }
}

/// Counts how many triangles use each edge. With `groups` (from [`weld`]) vertices at one
/// position count as one, so a closed mesh with uv seams is seen as closed.
pub fn edge_sharing(mesh: &Mesh, groups: Option<&[u32]>) -> EdgeSharing {
    let id = |i: u32| groups.map_or(i, |g| g[i as usize]);
    let mut uses: HashMap<[u32; 2], u32> = HashMap::with_capacity(mesh.triangles.len() * 2);
    for &[a, b, c] in &mesh.triangles {
        for (i, j) in [(a, b), (b, c), (c, a)] {
            let (i, j) = (id(i), id(j));
            if i != j {
                *uses.entry([i.min(j), i.max(j)]).or_insert(0) += 1;
            }
        }
    }
    let mut s = EdgeSharing { edges: uses.len(), ..Default::default() };
    for &n in uses.values() {
        match n {
            1 => s.open += 1,
            2 => s.shared_by_two += 1,
            _ => s.over_shared += 1,
        }
    }
    s
}

/// The widest crack: the largest distance between two vertices of one weld group (0 when
/// every group's copies coincide).
pub fn seam_gap(positions: &[Vec3], groups: &[u32]) -> f32 {
    positions.iter().zip(groups).map(|(p, &g)| p.distance(positions[g as usize])).fold(0.0, f32::max)
}

/// Whether vertices at one position (the copies a uv seam makes) move as one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Seams {
    /// Each copy moves by its own `kn·h(uv)·n`: where h differs across the seam, a crack opens.
    Split,
    /// Copies move by the mean of their moves, so they stay together and the mesh stays closed.
    #[default]
    Shared,
}

/// A truly displaced mesh and what happened.
#[derive(Clone, Debug)]
pub struct Displaced {
    /// The moved mesh, with normals recomputed from its new faces.
    pub mesh: Mesh,
    /// `h(uv)` per vertex.
    pub heights: Vec<f32>,
    /// The largest move, |v' − v|.
    pub max_move: f32,
    /// Vertices whose position another vertex shares (uv seam copies).
    pub seam_vertices: usize,
}

/// (7.3) True displacement: every vertex moves along its own unit normal by `kn·h(uv)`,
/// `v' = v + kn·h(uv)·n`, with `height` giving h at a uv. Then the normals are recomputed
/// from the moved faces (area-weighted, shared across seams). Needs uvs.
pub fn displace(mesh: &Mesh, kn: f32, seams: Seams, height: impl Fn(Vec2) -> f32) -> Result<Displaced> {
    let uvs = mesh.require_uvs("true displacement")?;
    let heights: Vec<f32> = uvs.iter().map(|&uv| height(uv)).collect();
    let mut positions: Vec<Vec3> = (0..mesh.positions.len())
        // (7.3) v' = v + kn·h(uv)·n
        .map(|i| displace_point(mesh.positions[i], mesh.normals[i], kn, heights[i]))
        .collect();
    let groups = weld(&mesh.positions);
    let seam_vertices = groups.iter().enumerate().filter(|&(i, &g)| g as usize != i).count();
    if seams == Seams::Shared && seam_vertices > 0 {
        let mut sum = vec![(Vec3::ZERO, 0u32); mesh.positions.len()];
        for (i, &g) in groups.iter().enumerate() {
            let s = &mut sum[g as usize];
            s.0 += positions[i] - mesh.positions[i];
            s.1 += 1;
        }
        // Every copy gets the same move, so copies that coincided still coincide.
        for (i, &g) in groups.iter().enumerate() {
            let (total, count) = sum[g as usize];
            positions[i] = mesh.positions[i] + total / count as f32;
        }
    }
    let max_move = positions.iter().zip(&mesh.positions).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max);
    let normals = welded_normals(&positions, &mesh.triangles, &groups);
    let moved = Mesh { positions, normals, normals_computed: true, ..mesh.clone() };
    Ok(Displaced { mesh: moved, heights, max_move, seam_vertices })
}

/// Area-weighted vertex normals from the faces, summed over each weld group so that the copies
/// of a seam vertex get one normal.
pub fn welded_normals(positions: &[Vec3], triangles: &[[u32; 3]], groups: &[u32]) -> Vec<Vec3> {
    let mut sum = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let face = (b - a).cross(c - a);
        for &i in t {
            sum[groups[i as usize] as usize] += face;
        }
    }
    groups.iter().map(|&g| sum[g as usize].normalize_or(Vec3::Y)).collect()
}
