//! Arithmetic a student can redo: every "a·b·c = d" (and "a + b = c", "a/b = c", "a − b = c",
//! "a^p = c", with RGB triples "(r, g, b)·k = (…)" too) in a lesson's printed text is
//! recomputed from the printed digits and compared with the printed result at its precision.

#![allow(dead_code)]

use tutor::lesson::LessonRun;

/// Every text a run prints: captions, key numbers, figure numbers, block titles and bodies.
pub fn texts(run: &LessonRun) -> Vec<String> {
    let mut out = Vec::new();
    for f in &run.figures {
        out.push(f.caption.clone());
        out.push(f.title.clone());
        for n in &f.numbers {
            out.push(n.name.clone());
            out.push(n.value.clone());
        }
    }
    for n in &run.numbers {
        out.push(n.name.clone());
        out.push(n.value.clone());
    }
    for b in &run.blocks {
        out.push(b.title.clone());
        out.push(b.body.clone());
    }
    out
}

/// One equation found in a text, recomputed.
#[derive(Debug)]
pub struct Check {
    /// The expression as printed.
    pub expression: String,
    /// The printed result.
    pub result: String,
    /// The expression's value from the printed digits.
    pub recomputed: Vec<f64>,
    /// Whether it rounds to the printed result.
    pub ok: bool,
}

fn allowed(c: char) -> bool {
    c.is_ascii_digit() || " .·/+−-()^,".contains(c)
}

fn is_operator(c: char) -> bool {
    "·/+−-^".contains(c)
}

/// The numeric expression just before `=` (a suffix) or just after it (a prefix). Two spaces
/// in a row end it (table columns), and a number glued to a word before it ("light 2 =") is
/// a name, not an expression.
fn suffix(s: &str) -> &str {
    let s = s.trim_end();
    let s = s.rfind("  ").map_or(s, |i| &s[i + 2..]);
    let start = s.char_indices().rev().take_while(|&(_, c)| allowed(c)).last().map_or(s.len(), |(i, _)| i);
    let before = s[..start].chars().next_back();
    if before.is_some_and(|c| c.is_alphanumeric() || "_′²³".contains(c)) {
        return "";
    }
    s[start..].trim_start_matches(|c: char| c == ' ' || c == ',' || c == ')').trim_end()
}

fn prefix(s: &str) -> &str {
    let s = s.trim_start();
    let s = s.find("  ").map_or(s, |i| &s[..i]);
    let end = s.char_indices().find(|&(_, c)| !allowed(c)).map_or(s.len(), |(i, _)| i);
    s[..end].trim_start().trim_end_matches(|c: char| c == ' ' || c == ',' || c == '(' || is_operator(c))
}

/// A tiny parser: numbers, (a, b, c) triples, unary and binary + − · / ^, parentheses.
struct Parser<'a> {
    chars: Vec<char>,
    at: usize,
    _text: &'a str,
}

type Value = Vec<f64>;

fn combine(a: Value, b: Value, f: impl Fn(f64, f64) -> f64) -> Option<Value> {
    match (a.len(), b.len()) {
        (x, y) if x == y => Some(a.iter().zip(&b).map(|(p, q)| f(*p, *q)).collect()),
        (1, _) => Some(b.iter().map(|q| f(a[0], *q)).collect()),
        (_, 1) => Some(a.iter().map(|p| f(*p, b[0])).collect()),
        _ => None,
    }
}

impl<'a> Parser<'a> {
    fn new(text: &'a str) -> Parser<'a> {
        Parser { chars: text.chars().filter(|c| *c != ' ').collect(), at: 0, _text: text }
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.at).copied()
    }

    fn sum(&mut self) -> Option<Value> {
        let mut v = self.product()?;
        while let Some(c) = self.peek() {
            if c == '+' || c == '−' || c == '-' {
                self.at += 1;
                let w = self.product()?;
                v = if c == '+' { combine(v, w, |a, b| a + b)? } else { combine(v, w, |a, b| a - b)? };
            } else {
                break;
            }
        }
        Some(v)
    }

    fn product(&mut self) -> Option<Value> {
        let mut v = self.power()?;
        while let Some(c) = self.peek() {
            if c == '·' || c == '/' {
                self.at += 1;
                let w = self.power()?;
                v = if c == '·' { combine(v, w, |a, b| a * b)? } else { combine(v, w, |a, b| a / b)? };
            } else {
                break;
            }
        }
        Some(v)
    }

    fn power(&mut self) -> Option<Value> {
        let v = self.unary()?;
        if self.peek() == Some('^') {
            self.at += 1;
            let w = self.unary()?;
            return combine(v, w, f64::powf);
        }
        Some(v)
    }

    fn unary(&mut self) -> Option<Value> {
        match self.peek()? {
            '−' | '-' => {
                self.at += 1;
                Some(self.unary()?.into_iter().map(|x| -x).collect())
            }
            '(' => {
                self.at += 1;
                let mut items = vec![self.sum()?];
                while self.peek() == Some(',') {
                    self.at += 1;
                    items.push(self.sum()?);
                }
                if self.peek() != Some(')') {
                    return None;
                }
                self.at += 1;
                if items.len() == 1 {
                    items.pop()
                } else if items.iter().all(|i| i.len() == 1) {
                    Some(items.into_iter().map(|i| i[0]).collect())
                } else {
                    None
                }
            }
            c if c.is_ascii_digit() => {
                let start = self.at;
                while self.peek().is_some_and(|c| c.is_ascii_digit() || c == '.') {
                    self.at += 1;
                }
                self.chars[start..self.at].iter().collect::<String>().parse().ok().map(|x| vec![x])
            }
            _ => None,
        }
    }

    fn all(mut self) -> Option<Value> {
        let v = self.sum()?;
        (self.at == self.chars.len()).then_some(v)
    }
}

/// A literal: one number or a triple of numbers, no operation.
fn literal_decimals(s: &str) -> Option<Vec<usize>> {
    let inner = s.trim().trim_start_matches('(').trim_end_matches(')');
    let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
    let mut out = Vec::new();
    for p in &parts {
        let digits = p.trim_start_matches(['−', '-']);
        if digits.is_empty() || !digits.chars().all(|c| c.is_ascii_digit() || c == '.') {
            return None;
        }
        out.push(digits.split_once('.').map_or(0, |(_, d)| d.len()));
    }
    (parts.len() == 1 && !s.contains('(') || parts.len() == 3).then_some(out)
}

/// Every equation "expression = literal" (or "literal = expression") in `text`, recomputed.
pub fn checks(text: &str) -> Vec<Check> {
    let mut out = Vec::new();
    for line in text.lines() {
        let eqs: Vec<usize> = line.match_indices('=').map(|(i, _)| i).collect();
        for &k in &eqs {
            let (left, right) = (suffix(&line[..k]), prefix(&line[k + 1..]));
            if !left.chars().any(|c| c.is_ascii_digit()) || !right.chars().any(|c| c.is_ascii_digit()) {
                continue;
            }
            let (expression, result) = match (literal_decimals(left), literal_decimals(right)) {
                (None, Some(_)) => (left, right),
                (Some(_), None) => (right, left),
                _ => continue,
            };
            let (Some(value), Some(printed)) = (Parser::new(expression).all(), Parser::new(result).all())
            else {
                continue;
            };
            let decimals = literal_decimals(result).unwrap();
            let ok = value.len() == printed.len()
                && value.iter().zip(&printed).zip(&decimals).all(|((v, p), d)| {
                    (v - p).abs() <= 0.5 * 10f64.powi(-(*d as i32)) + 1e-6 * p.abs() + 1e-12
                });
            out.push(Check { expression: expression.into(), result: result.into(), recomputed: value, ok });
        }
    }
    out
}

/// Fails with every equation of `texts` whose printed digits do not give its printed result;
/// returns how many were checked.
pub fn assert_products_recompute(what: &str, texts: &[String]) -> usize {
    let all: Vec<Check> = texts.iter().flat_map(|t| checks(t)).collect();
    let bad: Vec<String> = all
        .iter()
        .filter(|c| !c.ok)
        .map(|c| format!("  {} = {} (recomputed {:?})", c.expression, c.result, c.recomputed))
        .collect();
    assert!(
        bad.is_empty(),
        "{what}: printed results that the printed factors do not give:\n{}",
        bad.join("\n")
    );
    all.len()
}
