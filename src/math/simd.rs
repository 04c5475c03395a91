//! The instruction set the rendering loops are compiled for (the geometry chunks, the bands'
//! rasterizing, the lighting kernels and passes, the resolve), chosen when the program runs.
//!
//! In: the processor's features (detected once), or a level the user names (`--simd`); AVX2
//! where it is available and none is named ([`Simd::preferred`]).
//! Out: [`Simd::run`]: work ([`Vectorized`]) compiled for that level (SSE2, AVX2 or AVX-512),
//! so eight f32 lanes are one instruction rather than two, and eight f64 lanes two (AVX2) or
//! one (AVX-512) rather than four. What the work calls out of line keeps the baseline's code:
//! the general kernel's lanes (`Full`, one `illum::shade` call a lane) gain nothing.
//!
//! Invariant: every level gives the same results bit for bit. Only the width of the vector
//! instructions changes: the operations are IEEE-754's, rounded the same way, in the same
//! order. Multiplies and adds are never fused (Rust does not let the compiler contract them,
//! with FMA available or not) except where the code asks for a fused multiply-add
//! (`mul_add`, in the f64 power's exact products: one instruction at the AVX2 and AVX-512
//! levels, the C library's `fma` at the baseline, correctly rounded either way); division
//! and square root are correctly rounded at every width, and the library calls (`powf`) are
//! the same functions. Tests hold every level to lighting one point at a time: each
//! specialized kernel (`shading::kernel`), the Phong pass (`shading::phong`), the resolve
//! (`render::output`) and the PNG bytes (`tests/`).

use crate::error::Error;
use std::sync::atomic::{AtomicU8, Ordering};

/// An instruction-set level for the vectorized loops.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Simd {
    /// What every x86-64 processor has (SSE2), and the only level elsewhere.
    Baseline,
    /// AVX2 (with FMA, and POPCNT for counting a block's lit lanes): 256-bit vectors.
    Avx2,
    /// AVX-512 (F, VL, DQ, BW, with AVX2, FMA, F16C and POPCNT): 512-bit vectors, and masks.
    Avx512,
}

/// The level [`Simd::choose`] set (its index + 1), 0 while none is set.
static CHOSEN: AtomicU8 = AtomicU8::new(0);

impl Simd {
    /// Every level, lowest first.
    pub const ALL: [Simd; 3] = [Simd::Baseline, Simd::Avx2, Simd::Avx512];

    /// The level's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Simd::Baseline => "baseline",
            Simd::Avx2 => "avx2",
            Simd::Avx512 => "avx512",
        }
    }

    /// The level named `name` (`baseline`, `avx2`, `avx512`), whether or not this processor
    /// has it.
    pub fn parse(name: &str) -> Result<Simd, Error> {
        Simd::ALL.into_iter().find(|s| s.name() == name).ok_or_else(|| {
            Error::input(
                "--simd",
                format!("unknown level `{name}`: expected baseline, avx2 or avx512"),
            )
        })
    }

    /// Whether this processor can run the level.
    pub fn available(self) -> bool {
        match self {
            Simd::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Simd::Avx2 => {
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
                    && std::arch::is_x86_feature_detected!("popcnt")
            }
            // every feature `avx512` enables, those it implies (`avx2`, `fma`, `f16c`) too
            #[cfg(target_arch = "x86_64")]
            Simd::Avx512 => {
                std::arch::is_x86_feature_detected!("popcnt")
                    && std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
                    && std::arch::is_x86_feature_detected!("f16c")
                    && std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512vl")
                    && std::arch::is_x86_feature_detected!("avx512dq")
                    && std::arch::is_x86_feature_detected!("avx512bw")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The level the lighting loops run with unless one is chosen: AVX2 where the processor
    /// has it, else the baseline. AVX-512 must be asked for: on the 2-core Xeon we measure on
    /// it was the slowest of the three (docs/benchmarks.md, "Sixth session").
    pub fn preferred() -> Simd {
        if Simd::Avx2.available() {
            Simd::Avx2
        } else {
            Simd::Baseline
        }
    }

    /// The level the lighting loops run with: the one [`Simd::choose`] set, else
    /// [`Simd::preferred`].
    pub fn chosen() -> Simd {
        match CHOSEN.load(Ordering::Relaxed) {
            0 => Simd::preferred(),
            i => Simd::ALL[usize::from(i - 1)],
        }
    }

    /// Makes `level` the one the lighting loops run with, for the rest of the process; an
    /// error (nothing changed) when this processor does not have it.
    pub fn choose(level: Simd) -> Result<(), Error> {
        if !level.available() {
            let have = Simd::ALL.into_iter().filter(|s| s.available()).map(Simd::name);
            return Err(Error::input(
                "--simd",
                format!(
                    "this processor has no {}: it has {}",
                    level.name(),
                    have.collect::<Vec<_>>().join(", ")
                ),
            ));
        }
        let index = Simd::ALL.iter().position(|&s| s == level).expect("a level");
        CHOSEN.store(index as u8 + 1, Ordering::Relaxed);
        Ok(())
    }

    /// `work.run()`, compiled for this level: [`Vectorized::run`] is `#[inline(always)]`, and
    /// so is what it calls down to the kernel, so it is inlined into a function with the
    /// level's features and uses its vector instructions. A level this processor does not
    /// have runs the baseline.
    #[inline(always)]
    pub fn run<W: Vectorized>(self, work: W) -> W::Output {
        #[cfg(target_arch = "x86_64")]
        {
            if self == Simd::Avx512 && self.available() {
                // SAFETY: the processor has the features `avx512` enables (checked above).
                return unsafe { avx512(work) };
            }
            if self == Simd::Avx2 && self.available() {
                // SAFETY: the processor has AVX2, FMA and POPCNT (checked above).
                return unsafe { avx2(work) };
            }
        }
        work.run()
    }
}

/// Work [`Simd::run`] compiles for a level. Implementations mark `run` `#[inline(always)]`
/// (a closure could not be: compiled once, out of line, it would keep the baseline's code).
pub trait Vectorized {
    type Output;
    fn run(self) -> Self::Output;
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,popcnt")]
fn avx2<W: Vectorized>(work: W) -> W::Output {
    work.run()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f,avx512vl,avx512dq,avx512bw,popcnt")]
fn avx512<W: Vectorized>(work: W) -> W::Output {
    work.run()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_level_parses_from_its_name_and_an_unknown_name_is_an_error_naming_the_flag() {
        for s in Simd::ALL {
            assert_eq!(Simd::parse(s.name()).unwrap(), s);
        }
        let e = Simd::parse("sse9").unwrap_err().to_string();
        assert!(e.contains("--simd") && e.contains("sse9"), "{e}");
    }

    #[test]
    fn the_preferred_level_is_available_and_the_baseline_always_is() {
        assert!(Simd::Baseline.available());
        assert!(Simd::preferred().available());
        assert!(Simd::chosen().available());
    }

    /// Squares eight lanes.
    struct Squares([f32; 8]);

    impl Vectorized for Squares {
        type Output = [f32; 8];
        #[inline(always)]
        fn run(self) -> [f32; 8] {
            self.0.map(|v| v * v)
        }
    }

    #[test]
    fn every_level_runs_the_work_and_returns_its_value() {
        let x = [0.1_f32, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8];
        for s in Simd::ALL {
            assert_eq!(s.run(Squares(x)), x.map(|v| v * v));
        }
    }
}
