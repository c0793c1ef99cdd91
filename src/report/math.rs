//! A formula's LaTeX as MathML that renders: split into parts at its top-level `\quad`s, so a
//! long formula wraps between its clauses instead of running off a narrow page; each part
//! converted by latex2mathml; every ASCII hyphen-minus in the result turned into the minus
//! sign U+2212 (or, inside words, the hyphen U+2010), since a browser draws `-` as a short
//! dash that reads as a hyphen, not as minus.

use super::escape;

/// The parts of `tex` between its top-level `\quad` and `\qquad` (outside braces,
/// `\left … \right` and environments), trimmed, empty ones dropped.
pub fn split_parts(tex: &str) -> Vec<&str> {
    let bytes = tex.as_bytes();
    let (mut depth, mut start, mut parts) = (0i32, 0, Vec::new());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'{' => depth += 1,
            b'}' => depth -= 1,
            b'\\' => {
                let name_end = i + 1 + tex[i + 1..].bytes().take_while(u8::is_ascii_alphabetic).count();
                let name = &tex[i + 1..name_end];
                match name {
                    "left" | "begin" => depth += 1,
                    "right" | "end" => depth -= 1,
                    "quad" | "qquad" if depth == 0 => {
                        parts.push(&tex[start..i]);
                        start = name_end;
                    }
                    _ => {}
                }
                // A one-character command (`\;`, `\,`, `\{`) is skipped whole.
                i = if name.is_empty() { i + 2 } else { name_end };
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    parts.push(&tex[start..]);
    parts.into_iter().map(str::trim).filter(|p| !p.is_empty()).collect()
}

/// Replaces each ASCII `-` in the text of a MathML string (not in its tags or attributes) by
/// U+2212 MINUS SIGN, or by U+2010 HYPHEN inside `<mtext>`, where it joins words.
pub fn true_minus(mathml: &str) -> String {
    let mut out = String::with_capacity(mathml.len() + 16);
    let mut open: Vec<&str> = Vec::new();
    let mut rest = mathml;
    while let Some(lt) = rest.find('<') {
        let in_text = open.last() == Some(&"mtext");
        for c in rest[..lt].chars() {
            out.push(match c {
                '-' if in_text => '\u{2010}',
                '-' => '\u{2212}',
                c => c,
            });
        }
        let gt = lt + rest[lt..].find('>').map_or(rest.len() - lt, |g| g + 1);
        let tag = &rest[lt..gt];
        if let Some(closing) = tag.strip_prefix("</") {
            let name = closing.trim_end_matches('>').trim();
            if let Some(pos) = open.iter().rposition(|n| *n == name) {
                open.truncate(pos);
            }
        } else if !tag.ends_with("/>") && !tag.starts_with("<!") && !tag.starts_with("<?") {
            let name =
                tag[1..].split(|c: char| c.is_whitespace() || c == '>' || c == '/').next().unwrap_or("");
            open.push(name);
        }
        out.push_str(tag);
        rest = &rest[gt..];
    }
    out.push_str(rest);
    out
}

/// Brackets that stretch in MathML by default but not in LaTeX unless written with `\left`
/// and `\right` (which latex2mathml marks `stretchy="true"`): `(1 − s)(1 − t)c_{i,j}` keeps its
/// parentheses at the text's height instead of growing to the subscripts'.
const FIXED_BRACKETS: [&str; 10] = ["(", ")", "[", "]", "|", "⌊", "⌋", "⌈", "⌉", "∥"];

fn fixed_brackets(mathml: &str) -> String {
    let mut out = mathml.to_string();
    for b in FIXED_BRACKETS {
        out = out.replace(&format!("<mo>{b}</mo>"), &format!("<mo stretchy=\"false\">{b}</mo>"));
    }
    out
}

/// One part as display MathML, or `None` when latex2mathml cannot convert it (it fails, or
/// writes its "PARSE ERROR" text into the result).
fn part_mathml(tex: &str) -> Option<String> {
    let m = latex2mathml::latex_to_mathml(tex, latex2mathml::DisplayStyle::Block).ok()?;
    if m.contains("PARSE ERROR") || m.contains("<merror") {
        return None;
    }
    Some(fixed_brackets(&true_minus(&m)))
}

/// The formula as HTML: its parts as MathML in a wrapping row, each part scrolling sideways
/// on its own if it is still wider than the page (a 4×4 matrix product on a phone); or, when
/// any part does not convert, the plain text in a `<code>`, never a half-converted formula.
pub fn formula_html(tex: &str, text: &str) -> String {
    let parts: Option<Vec<String>> = split_parts(tex).into_iter().map(part_mathml).collect();
    match parts {
        Some(parts) if !parts.is_empty() => {
            let inner: String =
                parts.iter().map(|p| format!("<span class=\"part scroll\">{p}</span>")).collect();
            format!("<div class=\"math\">{inner}</div>")
        }
        _ => format!("<div class=\"math\"><code>{}</code></div>", escape(text)),
    }
}

/// Whether `tex` converts without error, part by part (the lessons' formulas are tested
/// with it).
pub fn converts(tex: &str) -> bool {
    split_parts(tex).into_iter().all(|p| part_mathml(p).is_some())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_formula_splits_at_its_top_level_quads_only() {
        let tex = r"a = 1,\quad b = \left( x \quad y \right),\qquad c = \frac{1}{2}";
        assert_eq!(split_parts(tex), vec!["a = 1,", r"b = \left( x \quad y \right),", r"c = \frac{1}{2}"]);
        let matrix = r"M = \begin{pmatrix} 1 & 0 \\ 0 & 1 \end{pmatrix}\quad{x \quad y}";
        assert_eq!(
            split_parts(matrix),
            vec![r"M = \begin{pmatrix} 1 & 0 \\ 0 & 1 \end{pmatrix}", r"{x \quad y}"]
        );
        // `\quadrant` is not `\quad`.
        assert_eq!(split_parts(r"\quadrant = 1"), vec![r"\quadrant = 1"]);
    }

    #[test]
    fn minus_in_math_becomes_u2212_and_attributes_keep_their_hyphens() {
        let m = "<math><mo>-</mo><mn>1</mn><mspace width=\"0.2em\" data-x=\"a-b\"/><mtext>top-left</mtext><mi>x</mi></math>";
        let out = true_minus(m);
        assert_eq!(
            out,
            "<math><mo>\u{2212}</mo><mn>1</mn><mspace width=\"0.2em\" data-x=\"a-b\"/><mtext>top\u{2010}left</mtext><mi>x</mi></math>"
        );
    }

    #[test]
    fn a_converted_formula_has_no_ascii_minus_in_its_text() {
        let html = formula_html(r"x = u\,W - 0.5,\quad s = x - i", "x = u·W − 0.5, s = x − i");
        assert_eq!(html.matches("<math").count(), 2, "{html}");
        assert_eq!(html.matches("<mo>\u{2212}</mo>").count(), 2, "{html}");
        assert!(!html.contains("<mo>-</mo>"), "{html}");
        let parens = formula_html(r"(1 - s)\,c_{i,j} = \left( \frac{a}{b} \right)", "");
        assert!(parens.contains("<mo stretchy=\"false\">(</mo>"), "plain ( keeps its size: {parens}");
        assert!(
            parens.contains("<mo stretchy=\"true\" form=\"prefix\">(</mo>"),
            "\\left( stretches: {parens}"
        );
    }

    #[test]
    fn a_formula_that_does_not_convert_falls_back_to_its_text() {
        let html = formula_html(r"\frac{1}{", "1/?");
        assert!(!html.contains("<math") && html.contains("<code>1/?</code>"), "{html}");
    }
}
