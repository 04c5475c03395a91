//! Flag values: numbers written as expressions, vectors, colours, image sizes, and their
//! validation with the flag's name in every message.

use shadelab::Error;
use shadelab::expr::{parse_number, parse_scalar_or_triple, parse_triple};
use shadelab::math::Rgb;

/// An image size, `WIDTHxHEIGHT` or one number for a square, checked.
pub fn size(input: &str, flag: &str) -> Result<(u32, u32), Error> {
    shadelab::limits::parse_image_size(input, flag)
}

pub fn number(input: &str, flag: &str) -> Result<f64, Error> {
    parse_number(input, flag)
}

pub fn vector(input: &str, flag: &str) -> Result<glam::DVec3, Error> {
    parse_triple(input, flag).map(glam::DVec3::from_array)
}

/// A colour or coefficient, scalar or `r,g,b`; every channel finite and ≥ 0.
pub fn colour(input: &str, flag: &str) -> Result<Rgb<f64>, Error> {
    let c = parse_scalar_or_triple(input, flag)?;
    match c.iter().find(|v| **v < 0.0) {
        Some(&v) => Err(Error::number(flag, v, "a finite number ≥ 0")),
        None => Ok(Rgb::from_channels(c)),
    }
}
