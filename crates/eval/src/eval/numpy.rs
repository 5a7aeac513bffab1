//! numpy's summation order, where TrackEval's results depend on it to the last bit: `np.sum`
//! and `np.mean` of float64 arrays add pairwise (eight running sums over blocks of up to 128,
//! larger arrays split in halves), not left to right.

/// `np.sum` of an array of `n` float64 values that are zero except at `terms` (place, value;
/// ascending places): the same additions numpy makes, zeros skipped (adding +0.0 to a sum of
/// non-negative terms changes nothing).
pub fn sparse_sum(n: usize, terms: &[(usize, f64)]) -> f64 {
    if terms.is_empty() {
        return 0.0;
    }
    if n < 8 {
        return terms.iter().fold(0.0, |s, t| s + t.1);
    }
    if n <= 128 {
        // Running sum j holds the places ≡ j (mod 8) below the last whole block of eight; the
        // rest are added one by one after the tree of the eight.
        let whole = n - n % 8;
        let mut r = [0.0f64; 8];
        let mut rest = Vec::new();
        for &(x, v) in terms {
            if x < whole { r[x % 8] += v } else { rest.push(v) }
        }
        let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        rest.iter().for_each(|&v| res += v);
        return res;
    }
    let half = n / 2;
    let half = half - half % 8;
    let cut = terms.partition_point(|t| t.0 < half);
    let right: Vec<(usize, f64)> = terms[cut..].iter().map(|&(x, v)| (x - half, v)).collect();
    sparse_sum(half, &terms[..cut]) + sparse_sum(n - half, &right)
}

/// `np.sum` of a dense float64 array.
pub fn sum(xs: &[f64]) -> f64 {
    let n = xs.len();
    if n < 8 {
        return xs.iter().fold(0.0, |s, &x| s + x);
    }
    if n <= 128 {
        let mut r: [f64; 8] = xs[..8].try_into().expect("eight");
        let whole = n - n % 8;
        for block in xs[8..whole].chunks_exact(8) {
            r.iter_mut().zip(block).for_each(|(s, &x)| *s += x);
        }
        let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        xs[whole..].iter().for_each(|&x| res += x);
        return res;
    }
    let half = n / 2;
    let half = half - half % 8;
    sum(&xs[..half]) + sum(&xs[half..])
}

/// `np.mean` of a float64 array.
pub fn mean(xs: &[f64]) -> f64 {
    sum(xs) / xs.len() as f64
}

#[cfg(test)]
mod tests {
    use super::{mean, sparse_sum, sum};

    /// numpy's pairwise order, not a left-to-right sum: these differ in the last bit.
    #[test]
    fn the_mean_adds_as_numpy_does() {
        let xs: Vec<f64> = (0..19).map(|i| 0.1 * f64::from(i) + 1e-3 / f64::from(i + 1)).collect();
        let pairwise = {
            let mut r: [f64; 8] = xs[..8].try_into().unwrap();
            (0..8).for_each(|j| r[j] += xs[8 + j]);
            (((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7])) + xs[16] + xs[17] + xs[18]) / 19.0
        };
        assert_eq!(mean(&xs), pairwise);
        assert_ne!(mean(&xs), xs.iter().sum::<f64>() / 19.0);
        assert_eq!(mean(&[1.0, 2.0, 4.0]), 7.0 / 3.0);
    }

    /// The sparse sum is the dense one with the zeros left out, for every size class.
    #[test]
    fn the_sparse_sum_equals_the_dense_one() {
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in [1, 7, 8, 19, 128, 129, 300, 1000, 5000] {
            let dense: Vec<f64> = (0..n).map(|_| if next() < 0.3 { next() * 100.0 } else { 0.0 }).collect();
            let terms: Vec<(usize, f64)> = dense.iter().enumerate().filter(|(_, v)| **v != 0.0).map(|(i, &v)| (i, v)).collect();
            assert_eq!(sparse_sum(n, &terms).to_bits(), sum(&dense).to_bits(), "n {n}");
        }
    }
}
