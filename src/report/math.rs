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

/// Marks a minus (or ±) sign that follows another operator or opens a group as a prefix operator, as
/// TeX does: `(−dU, −dV, 1)` reads as negation, not as `( − dU` with a binary operator's
/// spaces. MathML infers that only for the first child of a row, and latex2mathml's rows are flat.
fn unary_minus(mathml: &str) -> String {
    ["\u{2212}", "±"].into_iter().fold(mathml.to_string(), |m, sign| prefix_after_operators(&m, sign))
}

/// [`unary_minus`] for one sign.
fn prefix_after_operators(mathml: &str, sign: &str) -> String {
    let (infix, prefix) = (format!("<mo>{sign}</mo>"), format!("<mo form=\"prefix\">{sign}</mo>"));
    let mut out = String::with_capacity(mathml.len() + 64);
    let mut rest = mathml;
    while let Some(at) = rest.find(&infix) {
        out.push_str(&rest[..at]);
        let before = out.trim_end();
        // After an operator, but not after a closing bracket: `(a)−b` is binary.
        let follows_operator = before.strip_suffix("</mo>").is_some_and(|b| {
            let op = &b[b.rfind('>').map_or(0, |g| g + 1)..];
            !matches!(op, ")" | "]" | "}" | "|" | "⌋" | "⌉" | "∥" | "′")
        });
        let opens_group = before.ends_with('>') && !before.ends_with("/>") && {
            let tag_start = before.rfind('<').unwrap_or(0);
            !before[tag_start..].starts_with("</")
        };
        out.push_str(if follows_operator || opens_group { &prefix } else { &infix });
        rest = &rest[at + infix.len()..];
    }
    out.push_str(rest);
    out
}

/// Writes a prime as the glyph beside its base, not as a superscript of it: ′ already sits
/// high, so latex2mathml's `<msup><mi>p</mi><mo>′</mo></msup>` draws it raised twice.
fn level_primes(mathml: &str) -> String {
    let mut out = mathml.to_string();
    for prime in ["′", "″"] {
        let tail = format!("<mo>{prime}</mo></msup>");
        while let Some(end) = out.find(&tail) {
            // The <msup> this prime closes: the nearest one before it with its own nested ones closed.
            let mut depth = 0;
            let mut at = end;
            let open = loop {
                let Some(tag) = out[..at].rfind("msup>") else { break None };
                let start = out[..tag].rfind('<').unwrap_or(tag);
                if out[start..].starts_with("</") {
                    depth += 1;
                } else if depth == 0 {
                    break Some(start);
                } else {
                    depth -= 1;
                }
                at = start;
            };
            let Some(open) = open else { break };
            let inner = out[open + "<msup>".len()..end].to_string();
            out.replace_range(open..end + tail.len(), &format!("<mrow>{inner}<mo>{prime}</mo></mrow>"));
        }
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
    Some(level_primes(&fixed_brackets(&unary_minus(&true_minus(&m)))))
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
    fn a_minus_after_an_operator_or_opening_a_group_is_a_prefix_operator() {
        let html = formula_html(r"l = (-d, -e, 1) - x,\quad b = \pm n", "");
        assert!(html.contains("<mo form=\"prefix\">±</mo>"), "{html}");
        assert_eq!(html.matches("<mo form=\"prefix\">\u{2212}</mo>").count(), 2, "{html}");
        assert_eq!(html.matches("<mo>\u{2212}</mo>").count(), 1, "the binary one stays: {html}");
    }

    #[test]
    fn a_prime_sits_beside_its_base_not_above_it() {
        let m = "<math><msup><mi>p</mi><mo>′</mo></msup><mo>=</mo><msup><msup><mi>x</mi><mn>2</mn></msup><mo>′</mo></msup><msup><mi>y</mi><mn>2</mn></msup></math>";
        assert_eq!(
            level_primes(m),
            "<math><mrow><mi>p</mi><mo>′</mo></mrow><mo>=</mo><mrow><msup><mi>x</mi><mn>2</mn></msup><mo>′</mo></mrow><msup><mi>y</mi><mn>2</mn></msup></math>"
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
