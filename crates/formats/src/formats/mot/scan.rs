//! The first reader MOT lines meet: the plain shape `-?d+(.d+)?` between commas, then `\n` or
//! `\r\n`, with fewer than 8 digits before a dot and 16 after it — nearly every line any tool
//! writes — read with as few instructions and branches as the shape allows. A line of any
//! other shape (spaces, exponents, long numbers, blank lines, the last lines of the text) is
//! left to [`super::number_fields`], which takes a wider shape byte by byte or declines.

use super::{POW10_U64, digits_in, low_digits_value};

/// Bytes past a field's start that its reading may load (it loads eight at a time).
const SLACK: usize = 32;

/// The fields of the line starting at `at`, and the next line's start; `None` (with `values`
/// in any state) for a line of any other shape.
#[inline]
pub(super) fn plain_line(buf: &[u8], mut at: usize, values: &mut Vec<f64>) -> Option<usize> {
    let limit = buf.len().checked_sub(SLACK)?;
    values.clear();
    loop {
        if at > limit {
            return None;
        }
        let negative = buf[at] == b'-';
        at += usize::from(negative);
        let w = digit_values(buf, at);
        let whole = digits_in(w);
        // No digit, or eight or more before the dot: the wider reader's.
        if whole == 0 || whole == 8 {
            return None;
        }
        let mut mantissa = low_digits_value(w, whole);
        at += whole;
        let mut decimals = 0;
        if buf[at] == b'.' {
            let (w1, w2) = (digit_values(buf, at + 1), digit_values(buf, at + 9));
            let first = digits_in(w1);
            // The second word counts only after eight digits in the first.
            let second = if first == 8 { digits_in(w2) } else { 0 };
            if first == 0 || second == 8 {
                return None;
            }
            decimals = first + second;
            if whole + decimals > 19 {
                return None;
            }
            let fraction = low_digits_value(w1, first) * POW10_U64[second] + low_digits_value(w2, second);
            mantissa = mantissa * POW10_U64[decimals] + fraction;
            at += 1 + decimals;
        }
        // At most 19 digits: the mantissa may pass 2^53, never a u64.
        let v = super::decimal::decimal_value(mantissa, decimals);
        values.push(if negative { -v } else { v });
        match buf[at] {
            b',' => {
                at += 1;
                // One trailing comma before the line's end.
                match buf[at] {
                    b'\n' => return Some(at + 1),
                    b'\r' if buf[at + 1] == b'\n' => return Some(at + 2),
                    _ => {}
                }
            }
            b'\n' => return (values.len() > 1).then_some(at + 1),
            b'\r' if buf[at + 1] == b'\n' => return (values.len() > 1).then_some(at + 2),
            _ => return None,
        }
    }
}

/// Eight bytes from `at` as digit values (the first in the low byte): a digit's byte holds
/// 0..=9, and borrows from bytes below '0' run only upward, past the first non-digit.
#[inline(always)]
fn digit_values(buf: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(buf[at..at + 8].try_into().expect("eight bytes")).wrapping_sub(0x3030_3030_3030_3030)
}
