//! An exercise's model matrix: points by `M`, normals by its inverse transpose.
//!
//! In: the 16 numbers of a 4×4 matrix, row by row (as OpenGL's specification writes them,
//! column vectors: `P = M (p, 1)`).
//! Out: a [`ModelMatrix`] with its normal matrix `(A⁻¹)ᵀ` (A the upper-left 3×3), computed
//! exactly where the entries are exact (`(A⁻¹)ᵀ = cof(A) / det A`).
//!
//! Invariant: the matrix is affine (last row `0, 0, 0, 1`) and `A` is not singular; the
//! reader reports either violation at the `model` key.

use crate::exact::{Num, Triple};

#[derive(Clone, Debug, PartialEq)]
pub struct ModelMatrix {
    pub rows: [[Num; 4]; 4],
    /// `(A⁻¹)ᵀ`, rows.
    pub normal_rows: [[Num; 3]; 3],
}

/// Relative size under which a determinant counts as zero.
pub const SINGULAR_TOLERANCE: f64 = 1e-12;

fn row(m: &[[Num; 3]; 3], v: &Triple) -> Triple {
    let c = v.components();
    let dot = |r: &[Num; 3]| &r[0] * c[0] + &r[1] * c[1] + &r[2] * c[2];
    Triple::new(dot(&m[0]), dot(&m[1]), dot(&m[2]))
}

impl ModelMatrix {
    /// Validates and prepares; the error says what is wrong (the caller adds the place).
    pub fn new(rows: [[Num; 4]; 4]) -> Result<ModelMatrix, String> {
        let last: Vec<f64> = rows[3].iter().map(|n| n.value).collect();
        if last != [0.0, 0.0, 0.0, 1.0] {
            return Err(format!(
                "the last row is ({}), expected 0, 0, 0, 1 (an affine transform)",
                last.iter().map(f64::to_string).collect::<Vec<_>>().join(", ")
            ));
        }
        let a = |i: usize, j: usize| &rows[i][j];
        // cofactor C_ij = (−1)^(i+j) M_ij, written cyclically
        let cofactor = |i: usize, j: usize| {
            let (i1, i2, j1, j2) = ((i + 1) % 3, (i + 2) % 3, (j + 1) % 3, (j + 2) % 3);
            a(i1, j1) * a(i2, j2) - a(i1, j2) * a(i2, j1)
        };
        let c: [[Num; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| cofactor(i, j)));
        // det A = Σ_j a_0j C_0j
        let det = a(0, 0) * &c[0][0] + a(0, 1) * &c[0][1] + a(0, 2) * &c[0][2];
        let size = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| a(i, j).value.abs())
            .fold(0.0, f64::max);
        if !det.value.is_finite() || det.value.abs() <= SINGULAR_TOLERANCE * size.powi(3) {
            return Err("the upper-left 3×3 is singular (its determinant is 0): no normal matrix".into());
        }
        // (A⁻¹)ᵀ = cof(A) / det A
        let normal_rows = c.map(|r| r.map(|x| x / &det));
        Ok(ModelMatrix { rows, normal_rows })
    }

    fn upper(&self) -> [[Num; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| self.rows[i][j].clone()))
    }

    /// `M (p, 1)`: the upper 3×3 times `p`, plus the translation.
    pub fn point(&self, p: &Triple) -> Triple {
        let t = Triple::new(
            self.rows[0][3].clone(),
            self.rows[1][3].clone(),
            self.rows[2][3].clone(),
        );
        row(&self.upper(), p).add(&t)
    }

    /// `(A⁻¹)ᵀ n` (not normalized).
    pub fn normal(&self, n: &Triple) -> Triple {
        row(&self.normal_rows, n)
    }

    /// `A n`: the mistake of transforming a normal like a direction.
    pub fn normal_by_model(&self, n: &Triple) -> Triple {
        row(&self.upper(), n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn matrix(values: [[i64; 4]; 4]) -> Result<ModelMatrix, String> {
        ModelMatrix::new(values.map(|r| r.map(Num::integer)))
    }

    #[test]
    fn a_non_uniform_scale_transforms_normals_by_the_inverse_transpose() {
        let m = matrix([[2, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]).unwrap();
        let p = m.point(&Triple::new(Num::one(), Num::one(), Num::zero()));
        assert_eq!(p.to_array(), [3.0, 1.0, 0.0]);
        // the plane x + y = const keeps its normal perpendicular: (1/2, 1, 0)
        let n = m.normal(&Triple::new(Num::one(), Num::one(), Num::zero()));
        assert_eq!(n.to_array(), [0.5, 1.0, 0.0]);
        assert_eq!(
            m.normal_by_model(&Triple::new(Num::one(), Num::one(), Num::zero()))
                .to_array(),
            [2.0, 1.0, 0.0]
        );
    }

    #[test]
    fn singular_and_projective_matrices_are_refused() {
        let singular = matrix([[1, 2, 0, 0], [2, 4, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]).unwrap_err();
        assert!(singular.contains("singular"), "{singular}");
        let projective = matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 0]]).unwrap_err();
        assert!(projective.contains("affine"), "{projective}");
    }
}
