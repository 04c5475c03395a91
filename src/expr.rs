//! Numbers written as expressions: `0.5`, `1/2`, `sqrt(3)/2`, `√3/2`, `cos(30deg)`, `2^-3`.
//!
//! In: a string typed by a user (a flag value, a TOML given, a student's answer).
//! Out: its `f64` value, or an [`Error::Expression`] naming the field and what is wrong.
//!
//! Grammar (usual precedence, `^` right-associative and above unary minus as in maths,
//! so `-2^2 = -4`):
//! ```text
//! sum     = product (("+" | "-") product)*
//! product = unary (("*" | "/" | "·" | "×") unary | √-atom)*   // 3√2 = 3·√2, as forms print
//! unary   = ("-" | "+") unary | power
//! power   = postfix ("^" unary)?
//! postfix = atom ("deg" | "°")?          // degrees → radians
//! atom    = number | constant | "√" postfix | name "(" sum ")" | "(" sum ")"
//! ```
//! Constants: `pi`, `π`, `e`. Functions: `sqrt`, `cbrt`, `sin`, `cos`, `tan`, `asin`,
//! `acos`, `atan`, `exp`, `ln`, `log10`, `abs`. Trigonometric functions take radians;
//! write `30deg` or `30°` for degrees. The result must be finite.
//!
//! The parser computes with any [`Number`]: `f64` ([`parse_number`]) or [`Num`], the value
//! with its exact form ([`parse_exact`]: decimal literals are exact rationals, `sqrt` of a
//! rational and the sine, cosine and tangent of multiples of 15° are exact).
//!
//! Limits: chains need no recursion (`1^1^…^1`, `----x`, `√√…√x` and sums or products of any
//! length are read in loops); only parentheses and function calls nest, at most
//! [`MAX_NESTING`] deep, so no input can exhaust the stack: a deeper one is an error
//! naming the field.

use crate::error::{Error, excerpt};
use crate::exact::{Exact, Num};

/// The deepest nesting of parentheses and function calls an expression may have
/// (`((1))` and `sqrt(abs(1))` are 2 deep). Each level costs a few stack frames; 256 levels
/// stay far inside the smallest thread stack the crate runs on.
pub const MAX_NESTING: usize = 256;

/// What the parser computes with.
pub trait Number: Clone {
    /// A decimal literal as written, and its `f64`.
    fn literal(text: &str, value: f64) -> Self;
    fn value(&self) -> f64;
    fn pi() -> Self;
    fn e() -> Self;
    fn plus(self, other: Self) -> Self;
    fn minus(self, other: Self) -> Self;
    fn times(self, other: Self) -> Self;
    fn over(self, other: Self) -> Self;
    fn negated(self) -> Self;
    fn power(self, exponent: Self) -> Self;
    /// Degrees to radians.
    fn degrees(self) -> Self;
    /// One of the parser's functions (its domain already checked), by name.
    fn function(name: &str, x: Self) -> Option<Self>;
}

/// The `f64` of one of the parser's functions.
fn function_value(name: &str, x: f64) -> Option<f64> {
    Some(match name {
        "sqrt" => x.sqrt(),
        "cbrt" => x.cbrt(),
        "sin" => x.sin(),
        "cos" => x.cos(),
        "tan" => x.tan(),
        "asin" => x.asin(),
        "acos" => x.acos(),
        "atan" => x.atan(),
        "exp" => x.exp(),
        "ln" => x.ln(),
        "log10" => x.log10(),
        "abs" => x.abs(),
        _ => return None,
    })
}

impl Number for f64 {
    fn literal(_: &str, value: f64) -> Self {
        value
    }
    fn value(&self) -> f64 {
        *self
    }
    fn pi() -> Self {
        std::f64::consts::PI
    }
    fn e() -> Self {
        std::f64::consts::E
    }
    fn plus(self, other: Self) -> Self {
        self + other
    }
    fn minus(self, other: Self) -> Self {
        self - other
    }
    fn times(self, other: Self) -> Self {
        self * other
    }
    fn over(self, other: Self) -> Self {
        self / other
    }
    fn negated(self) -> Self {
        -self
    }
    fn power(self, exponent: Self) -> Self {
        self.powf(exponent)
    }
    fn degrees(self) -> Self {
        self.to_radians()
    }
    fn function(name: &str, x: Self) -> Option<Self> {
        function_value(name, x)
    }
}

impl Number for Num {
    fn literal(text: &str, value: f64) -> Self {
        Num::literal(text, value)
    }
    fn value(&self) -> f64 {
        self.value
    }
    fn pi() -> Self {
        Num {
            value: std::f64::consts::PI,
            exact: Exact::pi(),
        }
    }
    fn e() -> Self {
        Num::inexact(std::f64::consts::E)
    }
    fn plus(self, other: Self) -> Self {
        self + other
    }
    fn minus(self, other: Self) -> Self {
        self - other
    }
    fn times(self, other: Self) -> Self {
        self * other
    }
    fn over(self, other: Self) -> Self {
        self / other
    }
    fn negated(self) -> Self {
        -self
    }
    fn power(self, exponent: Self) -> Self {
        self.powf(&exponent)
    }
    fn degrees(self) -> Self {
        Num::degrees(&self)
    }
    fn function(name: &str, x: Self) -> Option<Self> {
        let value = function_value(name, x.value)?;
        let exact = match name {
            "sqrt" => x.exact.sqrt(),
            "sin" => x.exact.sin(),
            "cos" => x.exact.cos(),
            "tan" => x.exact.tan(),
            "abs" => x.exact.abs(x.value),
            _ => Exact::Unknown,
        };
        Some(Num { value, exact })
    }
}

/// Evaluates `input`; `field` names where it came from, for the error message.
pub fn parse_number(input: &str, field: &str) -> Result<f64, Error> {
    parse(input, field)
}

/// [`parse_number`] with the exact form carried along.
pub fn parse_exact(input: &str, field: &str) -> Result<Num, Error> {
    parse(input, field)
}

/// Evaluates `input` with numbers of type `T`.
pub fn parse<T: Number>(input: &str, field: &str) -> Result<T, Error> {
    let fail = |message: String| Error::Expression {
        field: field.to_string(),
        input: input.to_string(),
        message,
    };
    let mut parser = Parser {
        chars: input.chars().collect(),
        pos: 0,
        depth: 0,
        number: std::marker::PhantomData,
    };
    let value: T = parser.sum().map_err(fail)?;
    parser.skip_space();
    if parser.pos < parser.chars.len() {
        return Err(fail(format!(
            "unexpected `{}` at character {}",
            parser.chars[parser.pos],
            parser.pos + 1
        )));
    }
    if !value.value().is_finite() {
        return Err(fail(format!(
            "the value is {}, not a finite number",
            value.value()
        )));
    }
    Ok(value)
}

/// Reads `x,y,z` (each an expression) as three numbers. Commas inside parentheses belong
/// to the expression, so `sqrt(3)/2` is one component.
pub fn parse_triple(input: &str, field: &str) -> Result<[f64; 3], Error> {
    let parts = split_top_level(input);
    if parts.len() != 3 {
        return Err(Error::Expression {
            field: field.to_string(),
            input: input.to_string(),
            message: format!("expected three comma-separated numbers, found {}", parts.len()),
        });
    }
    Ok([
        parse_number(parts[0], field)?,
        parse_number(parts[1], field)?,
        parse_number(parts[2], field)?,
    ])
}

/// Reads a scalar `v` (the same in every channel) or a triple `r,g,b`.
pub fn parse_scalar_or_triple(input: &str, field: &str) -> Result<[f64; 3], Error> {
    if split_top_level(input).len() == 1 {
        let v = parse_number(input, field)?;
        Ok([v; 3])
    } else {
        parse_triple(input, field)
    }
}

/// Splits at the commas that are not inside parentheses.
pub fn split_top_level(input: &str) -> Vec<&str> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i32, 0usize);
    for (i, c) in input.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(input[start..i].trim());
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(input[start..].trim());
    parts
}

struct Parser<T> {
    chars: Vec<char>,
    pos: usize,
    /// Parentheses and function calls open at `pos`.
    depth: usize,
    number: std::marker::PhantomData<T>,
}

type Parsed<T> = Result<T, String>;

impl<T: Number> Parser<T> {
    fn skip_space(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].is_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.chars.get(self.pos).copied()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn eat_word(&mut self, word: &str) -> bool {
        self.skip_space();
        let w: Vec<char> = word.chars().collect();
        let end = self.pos + w.len();
        let followed_by_letter = self.chars.get(end).is_some_and(|c| c.is_alphanumeric());
        if end <= self.chars.len() && self.chars[self.pos..end] == w[..] && !followed_by_letter {
            self.pos = end;
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> Parsed<T> {
        let mut value = self.product()?;
        loop {
            if self.eat('+') {
                value = value.plus(self.product()?);
            } else if self.eat('-') || self.eat('−') {
                value = value.minus(self.product()?);
            } else {
                return Ok(value);
            }
        }
    }

    fn product(&mut self) -> Parsed<T> {
        let mut value = self.unary()?;
        loop {
            if self.eat('*') || self.eat('·') || self.eat('×') {
                value = value.times(self.unary()?);
            } else if self.peek() == Some('√') {
                // implicit multiplication before a root: 3√2/4 = 3·√2/4
                value = value.times(self.power()?);
            } else if self.eat('/') {
                let divisor = self.unary()?;
                if divisor.value() == 0.0 {
                    return Err("division by zero".into());
                }
                value = value.over(divisor);
            } else {
                return Ok(value);
            }
        }
    }

    /// Leading signs, read in a loop: whether they negate.
    fn signs(&mut self) -> bool {
        let mut negative = false;
        loop {
            if self.eat('-') || self.eat('−') {
                negative = !negative;
            } else if !self.eat('+') {
                return negative;
            }
        }
    }

    fn unary(&mut self) -> Parsed<T> {
        let negative = self.signs();
        let value = self.power()?;
        Ok(if negative { value.negated() } else { value })
    }

    /// `postfix ^ unary`, right-associative: `a^-b^c = a^(-(b^c))`. The chain is read into a
    /// list and folded from the right, so its length costs no stack.
    fn power(&mut self) -> Parsed<T> {
        let base = self.postfix()?;
        let mut exponents: Vec<(bool, T)> = Vec::new();
        while self.eat('^') {
            let negative = self.signs();
            exponents.push((negative, self.postfix()?));
        }
        let Some((mut negative, mut value)) = exponents.pop() else {
            return Ok(base);
        };
        // value = (±)exponents[i]; fold: below^value, below being the previous exponent or the base
        while let Some((below_negative, below)) = exponents.pop() {
            let exponent = if negative { value.negated() } else { value };
            value = below.power(exponent);
            negative = below_negative;
        }
        let exponent = if negative { value.negated() } else { value };
        Ok(base.power(exponent))
    }

    fn postfix(&mut self) -> Parsed<T> {
        let value = self.atom()?;
        Ok(self.degrees(value))
    }

    /// A `deg` or `°` suffix turns degrees into radians.
    fn degrees(&mut self, value: T) -> T {
        if self.eat_word("deg") || self.eat('°') {
            value.degrees()
        } else {
            value
        }
    }

    /// `√√…√x` (each `√` taking a postfix), read in a loop: the roots are counted, the
    /// innermost atom read, then each root applied from the inside out.
    fn roots(&mut self) -> Parsed<T> {
        let mut count = 0usize;
        while self.eat('√') {
            count += 1;
        }
        let mut value = self.atom()?;
        for _ in 0..count {
            let inner = self.degrees(value);
            value = root(inner)?;
        }
        Ok(value)
    }

    /// Enters a parenthesis or a function call: an error beyond [`MAX_NESTING`].
    fn enter(&mut self) -> Result<(), String> {
        self.depth += 1;
        if self.depth > MAX_NESTING {
            return Err(format!(
                "parentheses and function calls nest deeper than {MAX_NESTING} levels"
            ));
        }
        Ok(())
    }

    fn atom(&mut self) -> Parsed<T> {
        match self.peek() {
            None => Err("the expression ends too early".into()),
            Some('(') => {
                self.pos += 1;
                self.enter()?;
                let value = self.sum()?;
                if !self.eat(')') {
                    return Err("a `(` is not closed".into());
                }
                self.depth -= 1;
                Ok(value)
            }
            Some('√') => self.roots(),
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some('π') => {
                self.pos += 1;
                Ok(T::pi())
            }
            Some(c) if c.is_alphabetic() => self.named(),
            Some(c) => Err(format!("unexpected `{c}` at character {}", self.pos + 1)),
        }
    }

    fn number(&mut self) -> Parsed<T> {
        let start = self.pos;
        let digits = |p: &mut Self| {
            while p.pos < p.chars.len() && (p.chars[p.pos].is_ascii_digit() || p.chars[p.pos] == '.') {
                p.pos += 1;
            }
        };
        digits(self);
        // An exponent: 1e-30, 2.5E+3 (but not `e` the constant after a number: `2e` is 2·e? no: an error).
        if self.pos < self.chars.len() && matches!(self.chars[self.pos], 'e' | 'E') {
            let save = self.pos;
            self.pos += 1;
            if self.pos < self.chars.len() && matches!(self.chars[self.pos], '+' | '-') {
                self.pos += 1;
            }
            if self.pos < self.chars.len() && self.chars[self.pos].is_ascii_digit() {
                digits(self);
            } else {
                self.pos = save;
            }
        }
        let text: String = self.chars[start..self.pos].iter().collect();
        text.parse::<f64>()
            .map(|value| T::literal(&text, value))
            .map_err(|_| format!("`{}` is not a number", excerpt(&text)))
    }

    fn named(&mut self) -> Parsed<T> {
        let start = self.pos;
        while self.pos < self.chars.len()
            && (self.chars[self.pos].is_alphanumeric() || self.chars[self.pos] == '_')
        {
            self.pos += 1;
        }
        let name: String = self.chars[start..self.pos].iter().collect();
        match name.as_str() {
            "pi" => return Ok(T::pi()),
            "e" => return Ok(T::e()),
            "inf" | "infinity" | "nan" | "NaN" => {
                return Err(format!("`{name}` is not a finite number"));
            }
            _ => {}
        }
        if !self.eat('(') {
            return Err(format!("unknown name `{}`", excerpt(&name)));
        }
        self.enter()?;
        let x = self.sum()?;
        if !self.eat(')') {
            return Err(format!("`{}(` is not closed", excerpt(&name)));
        }
        self.depth -= 1;
        let v = x.value();
        let defined = match name.as_str() {
            "sqrt" => v >= 0.0,
            "asin" | "acos" => (-1.0..=1.0).contains(&v),
            "ln" | "log10" => v > 0.0,
            _ => true,
        };
        if !defined {
            return Err(match name.as_str() {
                "sqrt" => format!("the square root of {v} is not real"),
                _ => format!("{name}({v}) is undefined"),
            });
        }
        T::function(&name, x).ok_or_else(|| format!("unknown function `{}`", excerpt(&name)))
    }
}

fn root<T: Number>(x: T) -> Parsed<T> {
    if x.value() < 0.0 {
        Err(format!("the square root of {} is not real", x.value()))
    } else {
        Ok(T::function("sqrt", x).expect("sqrt is a function"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(s: &str) -> f64 {
        parse_number(s, "test").unwrap()
    }

    #[test]
    fn reads_the_forms_the_lecture_and_students_write() {
        assert_eq!(eval("0.5"), 0.5);
        assert_eq!(eval("1/2"), 0.5);
        assert!((eval("sqrt(3)/2") - 3f64.sqrt() / 2.0).abs() < 1e-15);
        assert!((eval("√3/2") - 3f64.sqrt() / 2.0).abs() < 1e-15);
        assert!((eval("√(2)/2") - 2f64.sqrt() / 2.0).abs() < 1e-15);
        assert!((eval("cos(30deg)") - 3f64.sqrt() / 2.0).abs() < 1e-15);
        assert!((eval("cos(60°)") - 0.5).abs() < 1e-15);
        assert_eq!(eval("1e-30"), 1e-30);
        assert_eq!(eval("2^-3"), 0.125);
        assert_eq!(eval("-2^2"), -4.0);
        assert_eq!(eval("2^3^2"), 512.0);
        assert_eq!(eval("3/8"), 0.375);
        assert!((eval("3√2/4") - 3.0 * 2f64.sqrt() / 4.0).abs() < 1e-15);
        assert!((eval("-√3/2") + 3f64.sqrt() / 2.0).abs() < 1e-15);
        assert!((eval("2·pi") - std::f64::consts::TAU).abs() < 1e-15);
        assert_eq!(eval(" 1 + 2 * 3 "), 7.0);
    }

    #[test]
    fn rejects_nonsense_with_the_field_named() {
        for bad in [
            "", "nan", "1/0", "sqrt(-1)", "foo(2)", "(1", "1 2", "2e", "inf", "1e400",
        ] {
            let err = parse_number(bad, "--kd").unwrap_err().to_string();
            assert!(err.starts_with("--kd"), "{bad}: {err}");
        }
    }

    #[test]
    fn triples_split_only_at_top_level_commas() {
        assert_eq!(parse_triple("0, sqrt(3)/2, 1/2", "v").unwrap()[2], 0.5);
        assert!(parse_triple("1,2", "v").is_err());
        assert_eq!(parse_scalar_or_triple("0.25", "k").unwrap(), [0.25; 3]);
    }
}
