//! The limits every input shares, each in one place.
//!
//! In: image sizes as a scene (`[image] width/height`) or a flag (`--size` of `bench` and
//! `tradeoff`) gives them; coordinates as a mesh or a scene gives them.
//! Out: the checked value, or an error naming the field or flag and the limit.
//!
//! The scene reader, the flags, the camera's viewport and the rasterizer's target all check
//! against these constants (`docs/reliability.md` lists them with the crate's other limits).

use crate::error::Error;

/// The largest image width or height, in pixels, anywhere (scenes, `--size`, viewports and
/// raster targets).
pub const MAX_IMAGE_SIDE: u32 = 16384;
/// The largest image area, in pixels: 8192 × 8192 (64 Mi pixels).
pub const MAX_IMAGE_PIXELS: u64 = 64 << 20;
/// The largest |coordinate| of a mesh vertex, in file or in world space: products of two
/// coordinates (cross products, squared distances) then stay far from overflowing f64.
pub const MAX_COORDINATE: f64 = 1e100;

/// What is wrong with an image of `width × height` pixels, if anything: a side outside
/// `1..=MAX_IMAGE_SIDE` or an area above [`MAX_IMAGE_PIXELS`].
pub fn image_size_problem(width: u64, height: u64) -> Option<String> {
    let side_ok = |s: u64| (1..=MAX_IMAGE_SIDE as u64).contains(&s);
    if side_ok(width) && side_ok(height) && width * height <= MAX_IMAGE_PIXELS {
        return None;
    }
    Some(format!(
        "{width} × {height} is not allowed, expected a width and height from 1 to {MAX_IMAGE_SIDE} \
         pixels, at most {MAX_IMAGE_PIXELS} pixels (8192 × 8192) in all"
    ))
}

/// `(width, height)` if [`image_size_problem`] finds nothing; an error at `field` otherwise.
pub fn check_image_size(width: u64, height: u64, field: &str) -> Result<(u32, u32), Error> {
    match image_size_problem(width, height) {
        None => Ok((width as u32, height as u32)),
        Some(problem) => Err(Error::input(field, problem)),
    }
}

/// Reads an image size given as `WIDTHxHEIGHT` (`640x480`, also `640×480`) or one number for
/// a square (`1024`), and checks it ([`check_image_size`]); errors name `flag`.
pub fn parse_image_size(text: &str, flag: &str) -> Result<(u32, u32), Error> {
    let bad = || {
        Error::input(
            flag,
            format!(
                "cannot read `{}`, expected WIDTHxHEIGHT such as 640x480, or one number for a square",
                crate::error::excerpt(text)
            ),
        )
    };
    let side = |s: &str| s.trim().parse::<u64>().map_err(|_| bad());
    let (width, height) = match text.split_once(['x', 'X', '×']) {
        Some((w, h)) => (side(w)?, side(h)?),
        None => {
            let s = side(text)?;
            (s, s)
        }
    };
    check_image_size(width, height, flag)
}

/// What is wrong with point `p`, if anything: a coordinate beyond ±[`MAX_COORDINATE`] or
/// not finite.
pub fn coordinate_problem(p: [f64; 3]) -> Option<String> {
    let c = p.iter().find(|c| c.is_nan() || c.abs() > MAX_COORDINATE)?;
    Some(format!(
        "coordinate {c:e} is beyond the limit of ±{MAX_COORDINATE:e}"
    ))
}

/// An error at `field` when [`coordinate_problem`] finds one.
pub fn check_coordinates(p: [f64; 3], field: &str) -> Result<(), Error> {
    match coordinate_problem(p) {
        None => Ok(()),
        Some(problem) => Err(Error::input(field, problem)),
    }
}

/// Bytes of memory this process can still count on: the kernel's estimate of what can be
/// allocated without swapping (`MemAvailable` in `/proc/meminfo`), lowered by the room left
/// under an address-space limit (`ulimit -v`) when one is set. `None` where neither is known.
pub fn available_memory() -> Option<u64> {
    let meminfo = std::fs::read_to_string("/proc/meminfo").ok();
    let available = meminfo.as_deref().and_then(|m| kilobytes(m, "MemAvailable:"));
    let under_limit = address_space_limit().map(|limit| {
        let status = std::fs::read_to_string("/proc/self/status").ok();
        let used = status
            .as_deref()
            .and_then(|s| kilobytes(s, "VmSize:"))
            .unwrap_or(0);
        limit.saturating_sub(used)
    });
    match (available, under_limit) {
        (Some(a), Some(l)) => Some(a.min(l)),
        (a, l) => a.or(l),
    }
}

/// A `Key:   1234 kB` line of a `/proc` file, in bytes.
fn kilobytes(text: &str, key: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kb: u64 = line[key.len()..]
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()?;
    Some(kb * 1024)
}

/// The soft address-space limit (`RLIMIT_AS`) in bytes, if one is set.
fn address_space_limit() -> Option<u64> {
    #[cfg(target_os = "linux")]
    {
        let mut limit = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        // SAFETY: getrlimit writes into the struct it is given and nothing else.
        let ok = unsafe { libc::getrlimit(libc::RLIMIT_AS, &mut limit) } == 0;
        (ok && limit.rlim_cur != libc::RLIM_INFINITY).then_some(limit.rlim_cur)
    }
    #[cfg(not(target_os = "linux"))]
    None
}

/// An error at `field` when `bytes` (an estimate of what a piece of work will allocate)
/// exceeds [`available_memory`]: checked before allocating, so the work fails at once with a
/// clear message instead of aborting (or swapping) half-way.
pub fn check_memory(bytes: u64, field: &str, what: &str) -> Result<(), Error> {
    match available_memory() {
        Some(available) if bytes > available => Err(Error::input(
            field,
            format!(
                "{what} needs about {} of memory and {} is available; choose a smaller image",
                gigabytes(bytes),
                gigabytes(available)
            ),
        )),
        _ => Ok(()),
    }
}

/// `1.23 GB` (decimal units, as `free -h` does not but `/usr/bin/time` readers expect).
fn gigabytes(bytes: u64) -> String {
    format!("{:.2} GB", bytes as f64 / 1e9)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_read_as_squares_or_width_by_height_and_checked_against_one_limit() {
        assert_eq!(parse_image_size("64x48", "--size").unwrap(), (64, 48));
        assert_eq!(parse_image_size("1024", "--size").unwrap(), (1024, 1024));
        assert_eq!(parse_image_size("8192×8192", "--size").unwrap(), (8192, 8192));
        assert_eq!(parse_image_size("16384x16", "--size").unwrap(), (16384, 16));
        for bad in [
            "0x0",
            "-3x4",
            "100000x2",
            "16385",
            "16384x16384",
            "8193x8192",
            "x",
            "1e3",
            "",
        ] {
            let err = parse_image_size(bad, "--size").unwrap_err().to_string();
            assert!(err.starts_with("--size: "), "{bad}: {err}");
        }
        let huge = "9".repeat(10_000);
        let err = parse_image_size(&huge, "--size").unwrap_err().to_string();
        assert!(err.len() < 300, "{err}");
    }

    #[test]
    fn coordinates_beyond_the_limit_or_not_finite_are_refused() {
        assert!(check_coordinates([1e100, -1e100, 0.0], "v").is_ok());
        for c in [1e101, -1e300, f64::NAN, f64::INFINITY] {
            assert!(check_coordinates([0.0, c, 0.0], "v").is_err(), "{c}");
        }
    }
}
