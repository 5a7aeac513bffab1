//! The double nearest a decimal `m / 10^k` (ties to even, as std's parser rounds), for the
//! numbers MOT files hold: up to 19 digits, up to 22 after the point. Up to 2^53 one division
//! of doubles rounds once (both operands exact). Past it — 32-bit floats printed in full, every
//! tracker box of MOT17's published results, have 16–17 digits and half of them are there — a
//! division could round twice: a 64 × 128-bit product with a precomputed reciprocal of 5^k
//! (Eisel and Lemire's method) places the value instead, with no division and no loop. The
//! product's error is bounded, and the rare value it cannot place (within that bound of a
//! halfway point, exact ties among them) is rounded exactly by [`quotient_rounded`].
//! (Measured slower: the product for every length, and both paths with a branch-free choice.)

/// `m / 10^k` correctly rounded, for `k ≤ MAX_DECIMALS`.
#[inline(always)]
pub(super) fn decimal_value(m: u64, k: usize) -> f64 {
    if k == 0 {
        // A u64 converts rounded to nearest, ties to even.
        return m as f64;
    }
    if m <= 1 << 53 {
        // Both operands exact: one division rounds once.
        return m as f64 / POW10[k];
    }
    let lz = m.leading_zeros();
    let w = m << lz;
    let (c_hi, c_lo) = RECIPROCALS[k];
    // P = w · c, 192 bits in p2:p1:(p0, unused): with c = ⌊2^b / 5^k⌋ + 1 over-estimating
    // 2^b / 5^k by at most 1, the exact X = w · 2^b / 5^k lies in (P − 2^64, P].
    let a = u128::from(w) * u128::from(c_hi);
    let b = u128::from(w) * u128::from(c_lo);
    let (p1, carry) = (a as u64).overflowing_add((b >> 64) as u64);
    let p2 = (a >> 64) as u64 + u64::from(carry);
    // P ∈ [2^190, 2^192): its top 54 bits are the 53 of the double and the one below them.
    let upper = (p2 >> 63) as u32;
    let shift = 9 + upper;
    let r = p2 >> shift;
    // r counts half ulps: an odd r is past a halfway point, an even one past a double. When the
    // bits of P below r exceed 2^64 ("a bit from the 65th up is set"), X has P's r; otherwise X
    // may lie just below r's point. Below a double both sides round to it (exact decimals of
    // 32-bit floats sit on one: a third of MOT17's long numbers); below a halfway point (ties
    // among them) the exact path decides.
    let below_high = p2 & ((1 << shift) - 1);
    if r & 1 == 1 && below_high == 0 && p1 >> 1 == 0 {
        return quotient_rounded(m, k);
    }
    // Round half up (ties went to the exact path); a carry out of 53 bits bumps the exponent.
    let mut mantissa = (r + 1) >> 1;
    let mut exponent = 138 + upper as i32 - B[k] - lz as i32 - k as i32;
    if mantissa == 1 << 53 {
        mantissa = 1 << 52;
        exponent += 1;
    }
    // mantissa · 2^exponent with mantissa in [2^52, 2^53): far from subnormal or overflow for
    // these inputs (1e-22 ≤ value < 2^64).
    f64::from_bits((((exponent + 52 + 1023) as u64) << 52) | (mantissa & ((1 << 52) - 1)))
}

/// The most digits after the point [`decimal_value`] takes: 10^22 is the largest power of ten
/// a double holds exactly.
pub(super) const MAX_DECIMALS: usize = 22;

/// The powers of ten a double holds exactly.
const POW10: [f64; 23] = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22];

/// For k ≤ 22, `b_k` = 127 + the bit length of 5^k, so that 2^b / 5^k ∈ (2^127, 2^128).
const B: [i32; 23] = {
    let mut b = [0i32; 23];
    let mut k = 0;
    while k < 23 {
        b[k] = 127 + (64 - POW5[k].leading_zeros()) as i32;
        k += 1;
    }
    b
};

/// 5^k for k ≤ 22 (below 2^52).
const POW5: [u64; 23] = super::powers(5);

/// ⌊2^(b_k) / 5^k⌋ + 1 as (high, low) 64-bit halves, for k ≤ 22 (k = 0 unused), computed by
/// long division at compile time.
const RECIPROCALS: [(u64, u64); 23] = {
    let mut table = [(0u64, 0u64); 23];
    let mut k = 1;
    while k < 23 {
        let d = POW5[k] as u128;
        // 2^b written out bit by bit from the top: a one, then b zeros. The quotient is below
        // 2^128, so a u128 shifted left keeps all of it.
        let (mut q, mut rem) = (0u128, 0u128);
        let mut i = 0;
        while i <= B[k] {
            rem = rem * 2 + if i == 0 { 1 } else { 0 };
            q <<= 1;
            if rem >= d {
                rem -= d;
                q |= 1;
            }
            i += 1;
        }
        q += 1;
        table[k] = ((q >> 64) as u64, q as u64);
        k += 1;
    }
    table
};

/// `mantissa / 10^decimals` rounded to nearest, ties to even (what std's parser gives the
/// decimal), for a mantissa of 64 bits and `decimals ≤ 22`, where one division of doubles
/// could round twice. m / 10^k = (m / 5^k) · 2^-k and 5^k is exact: a first quotient lies
/// within an ulp or two of the answer, and exact 128-bit integer arithmetic picks the
/// correctly rounded neighbour.
pub(super) fn quotient_rounded(mantissa: u64, decimals: usize) -> f64 {
    let d = POW5[decimals];
    if mantissa == 0 {
        return 0.0;
    }
    let guess = mantissa as f64 / d as f64;
    // guess = big · 2^e, big in [2^52, 2^53) (mantissa ≥ 1 and d < 2^53 keep it normal).
    let bits = guess.to_bits();
    let mut big = (bits & ((1 << 52) - 1)) | (1 << 52);
    let mut e = ((bits >> 52) & 0x7ff) as i32 - 1075;
    loop {
        // 2·d·2^-e·(m/d − big·2^e) against the half ulp d (both sides scaled to integers).
        let (a, b, half) = if e <= 0 {
            ((mantissa as u128) << (1 - e), 2 * big as u128 * d as u128, d as u128)
        } else {
            (2 * mantissa as u128, (big as u128 * d as u128) << (e + 1), (d as u128) << e)
        };
        let above = a >= b;
        let off = if above { a - b } else { b - a };
        // Below a power of two the next double down is half as far.
        let off = if !above && big == 1 << 52 { 2 * off } else { off };
        if off < half || (off == half && big.is_multiple_of(2)) {
            break;
        }
        if above {
            big += 1;
            if big == 1 << 53 {
                big = 1 << 52;
                e += 1;
            }
        } else {
            big -= 1;
            if big < 1 << 52 {
                big = (1 << 53) - 1;
                e -= 1;
            }
        }
    }
    // big < 2^53 is exact, and so is the power of two (the result is far from subnormal:
    // 2^-(52 + 22 · log2 10) at the least), built from its bits rather than by `powi`.
    big as f64 * f64::from_bits(((1023 + e - decimals as i32) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// `m / 10^k` written out: `k` digits after the point.
    fn decimal(m: u64, k: usize) -> String {
        let digits = m.to_string();
        if k == 0 {
            return digits;
        }
        let cut = digits.len().saturating_sub(k);
        format!("{}.{:0>k$}", if cut == 0 { "0" } else { &digits[..cut] }, &digits[cut..])
    }

    fn std_value(m: u64, k: usize) -> f64 {
        decimal(m, k).parse().unwrap()
    }

    proptest! {
        /// Every length, every place of the point: std's value, bit for bit.
        #[test]
        fn decimals_round_as_std(m in any::<u64>(), k in 0usize..23) {
            prop_assert_eq!(decimal_value(m, k).to_bits(), std_value(m, k).to_bits(), "{}", decimal(m, k));
        }

        /// The lengths MOT files hold most: 16–17 digits, a few before the point.
        #[test]
        fn printed_floats_round_as_std(m in 1_000_000_000_000_000u64..100_000_000_000_000_000, k in 12usize..17) {
            prop_assert_eq!(decimal_value(m, k).to_bits(), std_value(m, k).to_bits(), "{}", decimal(m, k));
        }

        /// Multiples of 5^k are exact quotients times powers of two: the ties and near-ties.
        #[test]
        fn exact_quotients_round_as_std(q in 1u64..(1 << 56), k in 1usize..23, s in 0u32..12) {
            let Some(m) = q.checked_mul(POW5[k]).and_then(|m| m.checked_shl(s)).filter(|m| m.leading_zeros() >= s) else { return Ok(()) };
            prop_assert_eq!(decimal_value(m, k).to_bits(), std_value(m, k).to_bits(), "{}", decimal(m, k));
        }

        /// The decimals nearest a halfway point between two doubles, on either side of it,
        /// where a product off by more than its bound would round the wrong way.
        #[test]
        fn decimals_beside_halfway_points_round_as_std(b in (1u64 << 52)..(1 << 53), e in -62i32..-41, k in 1usize..23, d in -2i64..3) {
            // The halfway point (2b + 1) · 2^(e − 1) times 10^k, to the nearest integer.
            let scaled = (u128::from(2 * b + 1) * u128::from(POW5[k])) << k;
            let shift = (1 - e) as u32;
            let m = (scaled + (1 << (shift - 1))) >> shift;
            let Some(m) = u64::try_from(m).ok().and_then(|m| m.checked_add_signed(d)) else { return Ok(()) };
            prop_assert_eq!(decimal_value(m, k).to_bits(), std_value(m, k).to_bits(), "{}", decimal(m, k));
        }

        /// Past 2^53 the hand-rounded quotient is std's, ties included.
        #[test]
        fn long_mantissas_round_as_std(m in (1u64 << 53)..u64::MAX, k in 0usize..23) {
            prop_assert_eq!(quotient_rounded(m, k).to_bits(), std_value(m, k).to_bits(), "{}", decimal(m, k));
        }
    }

    #[test]
    fn halfway_mantissas_round_to_even() {
        // 2^53 + 1 lies halfway between 2^53 and 2^53 + 2; 2^53 + 3 between + 2 and + 4.
        let mut cases = vec![
            ((1u64 << 53) + 1, 0),
            ((1 << 53) + 3, 0),
            ((1 << 54) + 2, 0),
            (18014398509481985, 1),
            (u64::MAX, 0),
            (u64::MAX, 22),
            ((1 << 63) - 1, 0),
            ((1 << 63) - 513, 0),
            ((1 << 63) - 512, 0),
            ((1 << 63) - 511, 0),
            ((1 << 62) - 257, 3),
            (10_000_000_000_000_000_000, 19),
            (1, 22),
            (1, 1),
            (5, 1),
            (15, 1),
            (25, 2),
            (1 << 63, 1),
            // 32-bit floats written out exactly (MOT17 tracker boxes): on a double, past 2^53.
            (12562720947265625, 13),
            (19483721923828125, 14),
            (36653814697265625, 14),
        ];
        // Halfway between two doubles exactly: (2j + 1) · 2^e · 10^k for small k.
        for k in 1..5 {
            for j in [(1u64 << 52) + 1, (1 << 52) + 2, (1 << 53) - 1] {
                if let Some(m) = (2 * j + 1).checked_mul(10u64.pow(k as u32)) {
                    cases.push((m, k));
                }
                if let Some(m) = (2 * j + 1).checked_mul(POW5[k]) {
                    cases.push((m, k));
                }
            }
        }
        for (m, k) in cases {
            let text = decimal(m, k);
            assert_eq!(quotient_rounded(m, k).to_bits(), std_value(m, k).to_bits(), "{text}");
            assert_eq!(decimal_value(m, k).to_bits(), std_value(m, k).to_bits(), "{text}");
        }
    }

    #[test]
    fn the_reciprocals_over_estimate_by_less_than_one() {
        // c_k · 5^k − 2^b_k lies in (0, 5^k]: checked with exact arithmetic on three words.
        for k in 1..23 {
            let (hi, lo) = RECIPROCALS[k];
            let d = u128::from(POW5[k]);
            let low = u128::from(lo) * d;
            let high = u128::from(hi) * d + (low >> 64);
            // The product as high · 2^64 + low's low word; 2^b = 2^(64 + t) · 2^64.
            let t = B[k] - 128;
            let over_high = high - (1u128 << (64 + t));
            let over = low & u128::from(u64::MAX);
            assert!(over_high == 0 && over > 0 && over <= d, "k {k}");
        }
    }
}
