//! Numbers as the lessons' figures and text print them. A product is computed from its factors
//! as printed, so that a student who multiplies the printed digits gets the printed result; and
//! a display scale ×k is 1 over the printed peak.

use glam::Vec3;

use crate::figure::format_number;

/// A number as printed, and the value a reader gets back from the printed digits.
#[derive(Clone, Debug, PartialEq)]
pub struct Shown {
    /// The digits, with a true minus sign (U+2212).
    pub text: String,
    /// The value of those digits.
    pub value: f32,
}

impl Shown {
    /// `v` with `decimals` decimals.
    pub fn fixed(v: f32, decimals: usize) -> Shown {
        Shown::from_text(format!("{v:.decimals$}"), v)
    }

    /// `v` with three significant digits, as [`format_number`] prints it.
    pub fn sig(v: f32) -> Shown {
        Shown::from_text(format_number(v), v)
    }

    fn from_text(text: String, v: f32) -> Shown {
        let value = text.parse().unwrap_or(v);
        Shown { text: text.replace('-', "−"), value }
    }
}

impl std::fmt::Display for Shown {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// The display scale that brings a peak to full brightness, from the printed peak: the panel
/// says "×k = 1/peak", and 1 over the printed peak rounds to the printed k.
#[derive(Clone, Debug)]
pub struct Scale {
    /// The peak as printed.
    pub peak: Shown,
    /// k = 1 / (printed peak), as printed.
    pub k: Shown,
}

impl Scale {
    /// The scale of `peak` (1 when there is nothing to scale).
    pub fn of(peak: f32) -> Scale {
        let peak = Shown::sig(peak);
        let k = if peak.value > 0.0 && peak.value.is_finite() { 1.0 / peak.value } else { 1.0 };
        Scale { peak, k: Shown::sig(k) }
    }

    /// The factor the image is multiplied by (unrounded 1/printed peak).
    pub fn factor(&self) -> f32 {
        if self.peak.value > 0.0 && self.peak.value.is_finite() {
            1.0 / self.peak.value
        } else {
            1.0
        }
    }

    /// "×1.98 = 1/0.505".
    pub fn text(&self) -> String {
        format!("×{} = 1/{}", self.k, self.peak)
    }
}

/// A vector's three components, each with `decimals` decimals.
pub fn vec_fixed(v: Vec3, decimals: usize) -> [Shown; 3] {
    [v.x, v.y, v.z].map(|c| Shown::fixed(c, decimals))
}

/// "(0.580, 0.475, 0.361)".
pub fn vec_text(v: &[Shown; 3]) -> String {
    format!("({}, {}, {})", v[0], v[1], v[2])
}

/// The values of printed components.
pub fn vec_value(v: &[Shown; 3]) -> Vec3 {
    Vec3::new(v[0].value, v[1].value, v[2].value)
}
