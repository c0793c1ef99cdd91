//! The lesson's measurements: every covered pixel of a plane render against the exact
//! ray–plane values.

use glam::DVec2;

use super::scene::{PlaneRender, PlaneScene};

/// The errors of one plane render over its covered pixels.
#[derive(Clone, Copy, Debug, Default)]
pub struct PlaneErrors {
    /// Covered pixels measured.
    pub covered: usize,
    /// Largest |uv_naive − uv_exact| (uv units) and where (screen x, y).
    pub naive_max: f64,
    /// Where the naive error is largest.
    pub naive_worst: (u32, u32),
    /// Mean |uv_naive − uv_exact| (uv units).
    pub naive_mean: f64,
    /// Largest naive error in texels of the texture.
    pub naive_max_texels: f64,
    /// Mean naive error in texels.
    pub naive_mean_texels: f64,
    /// Largest |uv − uv_exact| of the draw's own uv (uv units).
    pub drawn_max: f64,
    /// Where it is largest.
    pub drawn_worst: (u32, u32),
    /// Largest |uv_correct − uv_exact| (uv units).
    pub correct_max: f64,
    /// Largest |Z − Z_exact| / Z_exact of the view depth (3.3).
    pub depth_max_rel: f64,
    /// Where it is largest.
    pub depth_worst: (u32, u32),
    /// Largest relative error of α·w0 + β·w1 + γ·w2 as a depth.
    pub naive_depth_max_rel: f64,
    /// Largest |z_ndc − z_ndc_exact| (3.4).
    pub z_ndc_max: f64,
    /// Where it is largest.
    pub z_ndc_worst: (u32, u32),
    /// Largest |Σ weights − 1|.
    pub weight_sum_max: f64,
    /// Largest |uv_naive − uv_correct| (uv units).
    pub naive_vs_correct_max: f64,
}

/// The length of a uv difference in texels of a `texels.0` × `texels.1` texture.
pub fn in_texels(d: DVec2, texels: (u32, u32)) -> f64 {
    (d * DVec2::new(texels.0 as f64, texels.1 as f64)).length()
}

fn keep_max(max: &mut f64, at: &mut (u32, u32), value: f64, p: (u32, u32)) {
    if value > *max || !value.is_finite() {
        *max = if value.is_finite() { value } else { f64::INFINITY };
        *at = p;
    }
}

/// Measures `render` of `scene` against the ray–plane values at every covered pixel.
pub fn measure(scene: &PlaneScene, render: &PlaneRender, texels: (u32, u32)) -> PlaneErrors {
    let mut e = PlaneErrors::default();
    let (mut sum, mut sum_texels) = (0.0, 0.0);
    for (x, y, s) in render.covered() {
        let Some(exact) = scene.exact(x, y) else { continue };
        let p = (x, y);
        e.covered += 1;
        let naive = s.uv_naive.as_dvec2() - exact.uv;
        keep_max(&mut e.naive_max, &mut e.naive_worst, naive.length(), p);
        sum += naive.length();
        sum_texels += in_texels(naive, texels);
        e.naive_max_texels = e.naive_max_texels.max(in_texels(naive, texels));
        keep_max(&mut e.drawn_max, &mut e.drawn_worst, (s.uv.as_dvec2() - exact.uv).length(), p);
        e.correct_max = e.correct_max.max((s.uv_correct.as_dvec2() - exact.uv).length());
        let rel = |z: f32| (z as f64 - exact.view_depth).abs() / exact.view_depth;
        keep_max(&mut e.depth_max_rel, &mut e.depth_worst, rel(s.view_depth), p);
        e.naive_depth_max_rel = e.naive_depth_max_rel.max(rel(s.naive_depth));
        keep_max(&mut e.z_ndc_max, &mut e.z_ndc_worst, (s.z_ndc as f64 - exact.z_ndc).abs(), p);
        e.weight_sum_max = e.weight_sum_max.max((s.weight_sum as f64 - 1.0).abs());
        e.naive_vs_correct_max = e.naive_vs_correct_max.max((s.uv_naive - s.uv_correct).length() as f64);
    }
    if e.covered > 0 {
        e.naive_mean = sum / e.covered as f64;
        e.naive_mean_texels = sum_texels / e.covered as f64;
    }
    e
}

/// A line of pixels that a chart follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Line {
    /// The row at screen y.
    Row(u32),
    /// The column at x.
    Column(u32),
}

impl Line {
    /// The pixels of the line, in order (left to right, bottom to top).
    pub fn pixels(self, width: u32, height: u32) -> Vec<(u32, u32)> {
        match self {
            Line::Row(y) => (0..width).map(|x| (x, y)).collect(),
            Line::Column(x) => (0..height).map(|y| (x, y)).collect(),
        }
    }
}

/// The row (`by_row`) or column where the naive uv is furthest off in total.
pub fn chart_line(render: &PlaneRender, by_row: bool) -> Line {
    let fb = &render.fb;
    let n = if by_row { fb.height } else { fb.width };
    let mut totals = vec![0.0f32; n as usize];
    for (x, y, s) in render.covered() {
        totals[if by_row { y } else { x } as usize] += (s.uv_naive - s.uv_correct).length();
    }
    let best = totals.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).map(|(k, _)| k as u32);
    let k = best.filter(|&k| totals[k as usize] > 0.0).unwrap_or(n / 2);
    if by_row {
        Line::Row(k)
    } else {
        Line::Column(k)
    }
}
