//! MOT Challenge text files (gt, results, detections) and the TrackEval folder layout.
//!
//! Rows are `frame,id,left,top,width,height,conf[,class,visibility[,...]]` with 1-based frames.
//! Inside Footing frames are 0-based; the conversion happens here and nowhere else.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use crate::model::{BBox, Dataset, Keyframe, MediaRef, PersonId, Sequence, Source, Target, Track};

use super::FormatError;
use super::seqinfo::SeqInfo;

mod decimal;
mod scan;

/// The columns after the confidence: up to three (class, visibility, MOT15's world
/// coordinates) held inline, so ground-truth rows need no allocation each; embeddings spill.
pub type Tail = smallvec::SmallVec<[f64; 3]>;

/// One parsed row. `tail` holds every column after the confidence (class, visibility, … or an
/// appearance vector in embedding files).
#[derive(Clone, Debug, PartialEq)]
pub struct MotRow {
    /// 1-based, as in the file.
    pub frame: u32,
    pub id: i64,
    pub bbox: BBox,
    pub conf: f64,
    pub tail: Tail,
    /// 1-based line in the file, for later messages.
    pub line: usize,
}

impl MotRow {
    /// Column 8: the class in MOT16/17/20 ground truth.
    pub fn class(&self) -> Option<f64> {
        self.tail.first().copied()
    }

    /// Column 9: the visibility in MOT16/17/20 ground truth.
    pub fn visibility(&self) -> Option<f64> {
        self.tail.get(1).copied()
    }
}

/// A row as the evaluation reads it: the columns TrackEval's MOT reader uses and nothing
/// else, in 64 bytes (a [`MotRow`] takes 96): the rows of a sequence are many, and each byte of
/// them is written once and read twice while fresh in memory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxRow {
    /// 1-based, as in the file.
    pub frame: u32,
    /// 1-based line in the file (past u32's range, its largest: such a file's rows would not
    /// fit in memory anyway).
    pub line: u32,
    pub id: i64,
    /// left, top, width, height.
    pub bbox: [f64; 4],
    pub conf: f64,
    /// Column 8 (the class in MOT16/17/20 ground truth), NaN where the row has no such column
    /// (values read are always finite).
    pub class: f64,
}

/// A row type the readers build from a line's numbers once they are checked ([`row_of`]):
/// the frame and id as the reader's rules read them, every value of the line, its number.
pub trait ParsedRow: Sized {
    fn from_checked(frame: u32, id: i64, values: &[f64], line: usize) -> Self;
}

impl ParsedRow for MotRow {
    #[inline(always)]
    fn from_checked(frame: u32, id: i64, values: &[f64], line: usize) -> MotRow {
        MotRow {
            frame,
            id,
            bbox: BBox::new(values[2], values[3], values[4], values[5]),
            conf: values.get(6).copied().unwrap_or(1.0),
            tail: values.get(7..).map(Tail::from_slice).unwrap_or_default(),
            line,
        }
    }
}

impl ParsedRow for BoxRow {
    #[inline(always)]
    fn from_checked(frame: u32, id: i64, values: &[f64], line: usize) -> BoxRow {
        BoxRow {
            frame,
            line: u32::try_from(line).unwrap_or(u32::MAX),
            id,
            bbox: [values[2], values[3], values[4], values[5]],
            conf: values.get(6).copied().unwrap_or(1.0),
            class: values.get(7).copied().unwrap_or(f64::NAN),
        }
    }
}

/// Which reader's rules a file is read by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// Footing's own: a fractional frame or id is refused (a writer's bug, and an import must
    /// not guess); blank lines and `#` comments carry no row.
    Footing,
    /// TrackEval's (`_load_simple_text_file`, `mot_challenge_2d_box.py`), as `footing eval`
    /// reads file pairs: frames and ids truncated toward zero (`int(float(x))`, `astype(int)`).
    TrackEval,
    /// TrackEval's with its refusals, for its folder layout: a blank or `#` line, and a row of
    /// fewer than `min_columns` columns, stop TrackEval (7 in a tracker file: it reads the
    /// confidence; 8 in ground truth: the class) and are errors here too.
    TrackEvalFolder { min_columns: usize },
}

/// The one way to read MOT rows: the rule ([`Reading`]), the columns kept (the row type: every
/// column in [`MotRow`], the box alone in [`BoxRow`]), the source (a file, or bytes already in
/// memory named by a path for the messages) and, for files, whole or in pieces.
///
/// ```no_run
/// # use std::path::Path;
/// use footing_formats::formats::mot::{BoxRow, MotReader, MotRow, Reading};
/// let gt: Vec<MotRow> = MotReader::footing().read(Path::new("gt/gt.txt"))?;
/// let tr: Vec<BoxRow> = MotReader::new(Reading::TrackEval).in_pieces().read(Path::new("tracker.txt"))?;
/// # Ok::<(), footing_formats::formats::FormatError>(())
/// ```
///
/// Every row needs at least the 6 box columns; a 7th (confidence) defaults to 1.
pub struct MotReader<'s> {
    reading: Reading,
    pieces: bool,
    seen: Option<&'s mut Seen<'s>>,
}

/// What [`MotReader::seen_by`] hands each run of bytes to.
pub type Seen<'a> = dyn FnMut(&[u8]) + 'a;

impl<'s> MotReader<'s> {
    /// Rows by `reading`'s rules, a file read whole.
    pub fn new(reading: Reading) -> Self {
        MotReader { reading, pieces: false, seen: None }
    }

    /// Footing's own rule, as `footing import` reads.
    pub fn footing() -> Self {
        MotReader::new(Reading::Footing)
    }

    /// Read a file in pieces: each piece's whole lines parsed as soon as it is read into one
    /// small buffer, never a buffer the size of the file — fresh memory costs a page fault per
    /// 4 KiB, and a piece is parsed while in cache. Rows, line numbers and errors are the same.
    pub fn in_pieces(mut self) -> Self {
        self.pieces = true;
        self
    }

    /// [`MotReader::in_pieces`], handing `seen` each run of bytes as it is read (every byte of
    /// the file once, in order, until the end or the first error): to compare other files with
    /// this one without reading it twice.
    pub fn seen_by(mut self, seen: &'s mut Seen<'s>) -> Self {
        self.pieces = true;
        self.seen = Some(seen);
        self
    }

    /// The rows of the file at `path`.
    pub fn read<R: ParsedRow + Send>(self, path: &Path) -> Result<Vec<R>, FormatError> {
        if self.pieces {
            let mut none = |_: &[u8]| {};
            return read_pieces(path, self.reading, self.seen.unwrap_or(&mut none));
        }
        let bytes = crate::limits::read_file(path).map_err(|e| FormatError::io(path, e))?;
        parse_rows(&bytes, path, self.reading)
    }

    /// The rows of `bytes`, a file's contents (`path` names it in messages). Only lines the
    /// fast path declines need to be UTF-8: a line that is not is an error naming it.
    pub fn parse<R: ParsedRow + Send>(self, bytes: &[u8], path: &Path) -> Result<Vec<R>, FormatError> {
        parse_rows(bytes, path, self.reading)
    }
}

/// Rows of `bytes`: only lines the fast path declines need to be UTF-8 (the fast path
/// reads ASCII alone), so a file is not validated as a whole first.
fn parse_rows<R: ParsedRow + Send>(bytes: &[u8], path: &Path, reading: Reading) -> Result<Vec<R>, FormatError> {
    // Long files (detections with appearance vectors run to hundreds of MB) are parsed as two
    // halves on two threads, split after a newline; the first half's error wins, as it would
    // reading in order, and line numbers count on across the cut.
    const PARALLEL_MIN_BYTES: usize = 4 << 20;
    if bytes.len() < PARALLEL_MIN_BYTES {
        return parse_lines(bytes, 0, path, reading);
    }
    let mid = bytes.len() / 2;
    let Some(nl) = memchr::memchr(b'\n', &bytes[mid..]) else {
        return parse_lines(bytes, 0, path, reading);
    };
    let (first, second) = bytes.split_at(mid + nl + 1);
    let lines_before = memchr::memchr_iter(b'\n', first).count();
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| parse_lines(first, 0, path, reading));
        let b = parse_lines(second, lines_before, path, reading);
        (a.join().unwrap_or_else(|e| std::panic::resume_unwind(e)), b)
    });
    let mut rows = a?;
    rows.extend(b?);
    Ok(rows)
}

/// Parse the lines of `text`, which starts after `lines_before` lines of the file. Lines end
/// at `\n` (a `\r` before it dropped), as `str::lines` splits them.
fn parse_lines<R: ParsedRow>(text: &[u8], lines_before: usize, path: &Path, reading: Reading) -> Result<Vec<R>, FormatError> {
    // One allocation for the rows, of the right size (counting newlines is cheap next to
    // parsing), none per row. Blank and comment lines count too, so a file of newlines would
    // ask for ~96 bytes per byte: no more than the shortest rows (11 bytes) could fill.
    let mut rows = rows_for((memchr::memchr_iter(b'\n', text).count() + 1).min(text.len() / 11 + 1));
    parse_lines_into(text, lines_before, path, reading, &mut rows)?;
    Ok(rows)
}

/// Room for `wanted` rows, on huge pages where the kernel gives them; where even that is
/// refused the rows grow as they come (a refused reservation would abort).
fn rows_for<R>(wanted: usize) -> Vec<R> {
    let mut rows = Vec::new();
    if rows.try_reserve_exact(wanted).is_err() {
        rows = Vec::new();
    }
    crate::pages::prefer_huge_pages_for(&mut rows);
    rows
}

/// [`parse_lines`] appending to `rows`; how many lines `text` held.
fn parse_lines_into<R: ParsedRow>(text: &[u8], lines_before: usize, path: &Path, reading: Reading, rows: &mut Vec<R>) -> Result<usize, FormatError> {
    let mut values: Vec<f64> = Vec::with_capacity(16);
    let (mut at, mut line) = (0, lines_before);
    while at < text.len() {
        line += 1;
        // The plain shape, else the wider one byte by byte, else the general reader.
        let fast = scan::plain_line(text, at, &mut values).or_else(|| {
            values.clear();
            number_fields(text, at, &mut values)
        });
        if let Some(next) = fast {
            at = next;
        } else {
            let end = memchr::memchr(b'\n', &text[at..]).map_or(text.len(), |k| at + k);
            let raw = &text[at..end];
            let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
            at = end + 1;
            let raw = std::str::from_utf8(raw).map_err(|e| FormatError::at(path, line, None, format!("not UTF-8 text: {e}")))?;
            if !fields_slowly(raw, line, path, reading, &mut values)? {
                if let Reading::TrackEvalFolder { .. } = reading {
                    let what = if raw.trim().is_empty() { "a blank line" } else { "a `#` comment line" };
                    return Err(FormatError::at(path, line, None, format!("{what}: TrackEval's reader cannot read a file with one (it stops at the row)")));
                }
                continue;
            }
        }
        rows.push(row_of(&values, line, path, reading)?);
    }
    Ok(line - lines_before)
}

/// [`MotReader::in_pieces`]: the same rows, line numbers and errors as a whole read (both parse
/// with [`parse_lines_into`]).
fn read_pieces<R: ParsedRow>(path: &Path, reading: Reading, seen: &mut Seen<'_>) -> Result<Vec<R>, FormatError> {
    use std::io::Read;
    const PIECE: usize = 256 << 10;
    let io = |e| FormatError::io(path, e);
    let mut file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    crate::limits::check_file_len(len).map_err(io)?;
    let mut rows = Vec::new();
    let mut buf = vec![0u8; PIECE];
    let (mut filled, mut lines) = (0, 0);
    loop {
        let n = match file.read(&mut buf[filled..]) {
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(io(e)),
        };
        seen(&buf[filled..filled + n]);
        filled += n;
        // Whole lines only, until the end: a line goes on into the next piece.
        let whole = if n == 0 { filled } else { memchr::memrchr(b'\n', &buf[..filled]).map_or(0, |k| k + 1) };
        if whole > 0 {
            if lines == 0 {
                // Room for the rows the file holds if its lines are as long as the first
                // piece's, a tenth more: room reserved and not written is never touched.
                let per_piece = memchr::memchr_iter(b'\n', &buf[..whole]).count() + 1;
                let estimate = (len as f64 / whole as f64 * per_piece as f64 * 1.1) as usize + 16;
                rows = rows_for(estimate.min(len as usize / 11 + 1));
            }
            lines += parse_lines_into(&buf[..whole], lines, path, reading, &mut rows)?;
        }
        if n == 0 {
            return Ok(rows);
        }
        buf.copy_within(whole..filled, 0);
        filled -= whole;
        // A line longer than the buffer: room for more of it.
        if filled == buf.len() {
            buf.resize(2 * buf.len(), 0);
        }
    }
}

/// The fields of the line starting at `at`, in the one shape nearly every MOT file has:
/// numbers as `-?d+(.d+)?` between commas, spaces or tabs around them, at most one trailing
/// comma, then `\n`, `\r\n` or the end. The start of the next line, or `None` (with `values`
/// in any state) when the line is anything else; [`fields_slowly`] reads those.
/// Each value equals `str::parse::<f64>`'s: a mantissa below 2^53 over a power of ten up to
/// 10^22 is exact in both operands, and one IEEE division rounds correctly, as std does;
/// longer numbers go to std's parser itself.
fn number_fields(buf: &[u8], mut at: usize, values: &mut Vec<f64>) -> Option<usize> {
    let n = buf.len();
    let skip_blanks = |mut at: usize| {
        while at < n && (buf[at] == b' ' || buf[at] == b'\t') {
            at += 1;
        }
        at
    };
    // Where the line ends at `at` (a newline, CR LF, or the end of the text): the next line's start.
    let line_end = |at: usize| match buf.get(at) {
        None => Some(n),
        Some(b'\n') => Some(at + 1),
        Some(b'\r') if buf.get(at + 1) == Some(&b'\n') => Some(at + 2),
        _ => None,
    };
    loop {
        at = skip_blanks(at);
        let start = at;
        let negative = at < n && buf[at] == b'-';
        at += usize::from(negative);
        let (mut mantissa, mut digits) = (0u64, 0usize);
        at = read_digits(buf, at, &mut mantissa, &mut digits);
        if digits == 0 {
            return None;
        }
        let mut decimals = 0usize;
        if at < n && buf[at] == b'.' {
            let before = digits;
            at = read_digits(buf, at + 1, &mut mantissa, &mut digits);
            decimals = digits - before;
            if decimals == 0 {
                return None;
            }
        }
        // 19 digits cannot wrap a u64 and are rounded exactly ([`decimal::decimal_value`]);
        // past 19 digits or 10^22 std's parser reads the field.
        if digits > 19 || decimals > decimal::MAX_DECIMALS {
            // The field is ASCII: `-`, digits, one `.`.
            let v = std::str::from_utf8(&buf[start..at]).ok()?.parse::<f64>().ok()?;
            // Past f64's range std gives infinity: the general reader names the field.
            if !v.is_finite() {
                return None;
            }
            values.push(v);
        } else {
            let v = decimal::decimal_value(mantissa, decimals);
            values.push(if negative { -v } else { v });
        }
        at = skip_blanks(at);
        if let Some(next) = line_end(at) {
            return (values.len() > 1).then_some(next);
        }
        if buf[at] != b',' {
            return None;
        }
        at = skip_blanks(at + 1);
        if let Some(next) = line_end(at) {
            // `1,2,...,-1,`: one trailing empty field, a writer's habit TrackEval allows.
            return Some(next);
        }
    }
}

/// The decimal digits from `at` appended to `mantissa` (wrapping: past 19 digits the caller
/// reads the field again); where they stop. Eight bytes at a time: the first non-digit found
/// with bit tricks and the digits before it valued at once, so a field costs no branch per
/// digit (mispredicted loop exits were most of the parse time).
#[inline(always)]
fn read_digits(buf: &[u8], mut at: usize, mantissa: &mut u64, digits: &mut usize) -> usize {
    while let Some(chunk) = buf.get(at..at + 8) {
        let t = u64::from_le_bytes(chunk.try_into().expect("eight bytes")).wrapping_sub(0x3030_3030_3030_3030);
        let len = digits_in(t);
        if len == 0 {
            return at;
        }
        *mantissa = mantissa.wrapping_mul(POW10_U64[len]).wrapping_add(low_digits_value(t, len));
        *digits += len;
        at += len;
        if len < 8 {
            return at;
        }
    }
    while at < buf.len() && buf[at].is_ascii_digit() {
        *mantissa = mantissa.wrapping_mul(10).wrapping_add(u64::from(buf[at] - b'0'));
        *digits += 1;
        at += 1;
    }
    at
}

/// The number eight digit values 0..=9 (one a byte, little-endian: the first digit in the low
/// byte) spell, with three multiplications instead of eight (Lemire's SWAR reduction).
#[inline(always)]
fn digit_bytes_value(t: u64) -> u32 {
    const MASK: u64 = 0x0000_00FF_0000_00FF;
    const MUL1: u64 = 100 + (1_000_000 << 32);
    const MUL2: u64 = 1 + (10_000 << 32);
    let v = t.wrapping_mul(10).wrapping_add(t >> 8);
    ((((v & MASK).wrapping_mul(MUL1)).wrapping_add(((v >> 16) & MASK).wrapping_mul(MUL2))) >> 32) as u32
}

/// How many of the word's bytes, from the low one, are digits (0..=8), for a word of eight
/// bytes less `'0'` each.
#[inline(always)]
fn digits_in(t: u64) -> usize {
    // A byte's high bit is set from the first non-digit on (a byte below '0' borrows, one
    // above '9' overflows 0x76; carries and borrows only run to higher bytes).
    let non_digit = (t.wrapping_add(0x7676_7676_7676_7676) | t) & 0x8080_8080_8080_8080;
    (non_digit.trailing_zeros() / 8) as usize
}

/// The value of the word's low `n ≤ 8` digits (moved to the top bytes, leading zeros below
/// them; through a u128 so that n = 0 shifts everything out).
#[inline(always)]
fn low_digits_value(t: u64, n: usize) -> u64 {
    u64::from(digit_bytes_value((u128::from(t) << (64 - 8 * n)) as u64))
}

/// `base^k` for k < N (all exact in a u64 for the tables below).
const fn powers<const N: usize>(base: u64) -> [u64; N] {
    let mut p = [1u64; N];
    let mut i = 1;
    while i < N {
        p[i] = p[i - 1] * base;
        i += 1;
    }
    p
}

/// 10^k for k ≤ 19.
const POW10_U64: [u64; 20] = powers(10);

/// Any line [`number_fields`] does not take: blank lines and `#` comments (`Ok(false)`: no
/// row), whitespace-separated columns, exponents, `nan`/`inf` (refused), and the errors.
fn fields_slowly(raw: &str, line: usize, path: &Path, reading: Reading, values: &mut Vec<f64>) -> Result<bool, FormatError> {
    values.clear();
    let content = raw.trim();
    // Blank lines and `#` comments (converters write a header) carry no row.
    if content.is_empty() || content.starts_with('#') {
        return Ok(false);
    }
    let mut col = 1;
    // `,` (with or without spaces after it) as MOTChallenge writes, else whitespace. TrackEval's
    // `csv.Sniffer` also takes `;` (as spreadsheets in many locales write); Datumaro's MOT
    // reader does not, nor does Footing's import.
    let separators: &[char] = if reading == Reading::Footing { &[','] } else { &[',', ';'] };
    let separator = separators.iter().copied().find(|&c| content.contains(c));
    let comma = separator.is_some();
    let fields: Box<dyn Iterator<Item = &str>> = match separator {
        Some(c) => Box::new(content.split(c)),
        None => Box::new(content.split_ascii_whitespace()),
    };
    let mut fields = fields.peekable();
    while let Some(field) = fields.next() {
        let f = field.trim();
        // One trailing empty field (`1,2,...,-1,`) is a writer's habit, as TrackEval allows.
        if f.is_empty() && comma && fields.peek().is_none() && !values.is_empty() {
            break;
        }
        let v: f64 = f.parse().map_err(|_| {
            let what = if f.is_empty() { "an empty field".to_string() } else { format!("'{f}'") };
            FormatError::at(path, line, Some(col), format!("{what} is not a number (column {})", values.len() + 1))
        })?;
        if !v.is_finite() {
            return Err(FormatError::at(path, line, Some(col), format!("'{f}' is not a finite number")));
        }
        values.push(v);
        col += field.len() + 1;
    }
    Ok(true)
}

/// One row from a line's numbers, checked.
#[inline(always)]
fn row_of<R: ParsedRow>(values: &[f64], line: usize, path: &Path, reading: Reading) -> Result<R, FormatError> {
    if values.len() < 6 {
        return Err(FormatError::at(path, line, None, format!("{} columns; a MOT row needs at least frame,id,left,top,width,height", values.len())));
    }
    if let Reading::TrackEvalFolder { min_columns } = reading
        && values.len() < min_columns
    {
        let needs = if min_columns >= 8 { "8 in ground truth (…,conf,class)" } else { "7 in a tracker file (…,height,conf)" };
        return Err(FormatError::at(path, line, None, format!("{} columns: TrackEval needs at least {needs}", values.len())));
    }
    // Truncated by casts (toward zero, as Python's `int` and NumPy's `astype(int)`), not `trunc`
    // (a libm call on x86-64's baseline, per row).
    let truncated = |v: f64| if v.abs() < 4_503_599_627_370_496.0 { (v as i64) as f64 } else { v };
    let (frame, id) = if reading == Reading::Footing { (values[0], values[1]) } else { (truncated(values[0]), truncated(values[1])) };
    if !(1.0..=f64::from(u32::MAX)).contains(&frame) || f64::from(frame as u32) != frame {
        return Err(FormatError::at(path, line, Some(1), format!("frame {frame} is not a whole number ≥ 1 (MOT frames start at 1)")));
    }
    if let Some(e) = crate::limits::frames_error(frame as u64) {
        return Err(FormatError::at(path, line, Some(1), format!("frame {frame}: {e}")));
    }
    if !is_whole(id) {
        return Err(FormatError::at(path, line, None, format!("id {} is not a whole number", values[1])));
    }
    Ok(R::from_checked(frame as u32, id as i64, values, line))
}

/// `v.fract() == 0.0` without the libm call: from 2^52 on every double is whole.
fn is_whole(v: f64) -> bool {
    v.is_finite() && (v.abs() >= 4_503_599_627_370_496.0 || (v as i64) as f64 == v)
}

/// Which MOTChallenge benchmark's rule reads a ground-truth file, as TrackEval's `BENCHMARK`:
/// MOT15 files have no class column (columns 8–10 are world coordinates or -1), later ones
/// keep class 1 rows not zero-marked and drop tracker boxes on distractors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotBenchmark {
    Mot15,
    Mot16,
    Mot17,
    Mot20,
}

impl MotBenchmark {
    pub const NAMES: [&'static str; 4] = ["MOT15", "MOT16", "MOT17", "MOT20"];

    pub fn parse(s: &str) -> Option<MotBenchmark> {
        match s.to_ascii_uppercase().as_str() {
            "MOT15" | "2D_MOT_2015" => Some(MotBenchmark::Mot15),
            "MOT16" => Some(MotBenchmark::Mot16),
            "MOT17" => Some(MotBenchmark::Mot17),
            "MOT20" => Some(MotBenchmark::Mot20),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            MotBenchmark::Mot15 => "MOT15",
            MotBenchmark::Mot16 => "MOT16",
            MotBenchmark::Mot17 => "MOT17",
            MotBenchmark::Mot20 => "MOT20",
        }
    }

    /// The file has a class column.
    pub fn has_classes(self) -> bool {
        self != MotBenchmark::Mot15
    }

    /// TrackEval's distractor classes (person on vehicle, static person, distractor,
    /// reflection; MOT20 adds non-motorized vehicle).
    pub fn is_distractor(self, class: i64) -> bool {
        match self {
            MotBenchmark::Mot15 => false,
            MotBenchmark::Mot20 => matches!(class, 2 | 6 | 7 | 8 | 12),
            _ => matches!(class, 2 | 7 | 8 | 12),
        }
    }

    /// The rule a file's own columns call for: a class column of whole numbers 1–13 and a
    /// visibility in [0, 1] make it MOT16+ ground truth; 0/1 flags in column 7 with other
    /// columns 8–10 (or none) make it MOT15 ground truth; anything else is tracker output.
    pub fn detect(rows: &[MotRow]) -> Option<MotBenchmark> {
        let first = rows.first()?;
        let classes = rows.iter().all(|r| {
            r.class().is_some_and(|c| c.fract() == 0.0 && (1.0..=13.0).contains(&c))
                && r.visibility().is_some_and(|v| (0.0..=1.0).contains(&v))
                && r.tail.len() <= 3
        });
        if classes {
            return Some(MotBenchmark::Mot17);
        }
        let flags = rows.iter().all(|r| r.conf == 0.0 || r.conf == 1.0);
        (flags && first.tail.len() <= 3).then_some(MotBenchmark::Mot15)
    }

    /// TrackEval keeps a GT row when `int(conf) != 0` (and, with classes, `class == 1`).
    fn keeps(self, r: &MotRow) -> Result<(), Skip> {
        if r.conf.trunc() == 0.0 {
            return Err(Skip::ZeroMarked);
        }
        match r.class() {
            Some(c) if self.has_classes() && c != 1.0 => Err(Skip::Class(c as i64)),
            _ => Ok(()),
        }
    }
}

enum Skip {
    ZeroMarked,
    Class(i64),
}

/// Rows a ground-truth rule left out, and why.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Skipped {
    pub zero_marked: usize,
    pub by_class: BTreeMap<i64, usize>,
}

impl Skipped {
    pub fn total(&self) -> usize {
        self.zero_marked + self.by_class.values().sum::<usize>()
    }

    pub fn describe(&self) -> String {
        let mut parts = Vec::new();
        if self.zero_marked > 0 {
            parts.push(format!("{} marked ignore (column 7 is 0)", self.zero_marked));
        }
        if !self.by_class.is_empty() {
            let classes: Vec<String> = self.by_class.iter().map(|(c, n)| format!("class {c}: {n}")).collect();
            parts.push(format!("{} not of class 1 ({})", self.by_class.values().sum::<usize>(), classes.join(", ")));
        }
        parts.join(", ")
    }
}

/// What an imported MOT file holds, and how rows were filtered.
#[derive(Debug)]
pub struct MotImport {
    pub sequence: Sequence,
    /// Rows a ground-truth rule left out.
    pub skipped: Skipped,
    /// The rule the rows were read by (`None`: tracker output or detections, every row kept).
    pub benchmark: Option<MotBenchmark>,
    /// The rule was chosen from the columns, not given.
    pub detected: bool,
}

/// Turn MOT rows into persons of `target`: every row a keyframe, gaps closed by `outside`.
/// `info` gives the sequence's size and length; without it they come from the boxes.
/// `benchmark` forces a ground-truth rule; without it the columns decide ([`MotBenchmark::detect`]).
pub fn import_rows(
    rows: &[MotRow],
    target: Target,
    name: &str,
    info: Option<&SeqInfo>,
    path: &Path,
    benchmark: Option<MotBenchmark>,
) -> Result<MotImport, FormatError> {
    let detected = benchmark.is_none();
    let benchmark = benchmark.or_else(|| MotBenchmark::detect(rows));
    if let Some(b) = benchmark.filter(|b| b.has_classes())
        && let Some(r) = rows.iter().find(|r| r.class().is_none())
    {
        return Err(FormatError::at(
            path,
            r.line,
            None,
            format!("{} ground truth needs a class in column 8 (use --mot-benchmark MOT15 for files without one)", b.name()),
        ));
    }
    let is_gt = benchmark.is_some();
    let mut skipped = Skipped::default();
    let mut by_id: BTreeMap<i64, Vec<&MotRow>> = BTreeMap::new();
    for r in rows {
        // TrackEval scores only the rows its benchmark rule keeps; keep the same ones.
        if let Some(b) = benchmark {
            match b.keeps(r) {
                Ok(()) => {}
                Err(Skip::ZeroMarked) => {
                    skipped.zero_marked += 1;
                    continue;
                }
                Err(Skip::Class(c)) => {
                    *skipped.by_class.entry(c).or_default() += 1;
                    continue;
                }
            }
        }
        if r.id < 0 {
            return Err(FormatError::at(path, r.line, Some(1), "row without identity (id -1): link detections into tracks first with `footing track`"));
        }
        if r.id > i64::from(u32::MAX) {
            return Err(FormatError::at(path, r.line, None, format!("id {} is too large", r.id)));
        }
        by_id.entry(r.id).or_default().push(r);
    }
    let last_frame = rows.iter().map(|r| r.frame).max().unwrap_or(0);
    let from_boxes = || {
        let w = rows.iter().map(|r| r.bbox.right()).fold(1.0f64, f64::max).ceil() as u32;
        let h = rows.iter().map(|r| r.bbox.bottom()).fold(1.0f64, f64::max).ceil() as u32;
        (w, h)
    };
    let (width, height, frame_count, fps) = match info {
        Some(i) => {
            let (bw, bh) = if i.width == 0 || i.height == 0 { from_boxes() } else { (i.width, i.height) };
            let length = if i.missing.contains(&"seqLength") { last_frame } else { i.length };
            (if i.width == 0 { bw } else { i.width }, if i.height == 0 { bh } else { i.height }, length, i.frame_rate)
        }
        None => {
            let (w, h) = from_boxes();
            (w, h, last_frame, 25.0)
        }
    };
    if let Some(r) = rows.iter().find(|r| r.frame > frame_count) {
        return Err(FormatError::at(path, r.line, Some(1), format!("frame {} is past the sequence's length {frame_count}", r.frame)));
    }
    if let Some(e) = crate::limits::frames_error(u64::from(frame_count)) {
        return Err(FormatError::file(path, e));
    }
    // A crowd has hundreds of people, not millions: refuse a frame past the limit, naming it.
    let max_boxes = crate::limits::max_boxes_per_frame();
    let mut per_frame: std::collections::HashMap<u32, usize> = std::collections::HashMap::new();
    for r in by_id.values().flatten() {
        let n = per_frame.entry(r.frame).or_default();
        *n += 1;
        if *n > max_boxes {
            return Err(FormatError::at(
                path,
                r.line,
                None,
                format!("frame {} holds more than {max_boxes} boxes, Footing's limit (raise it with FOOTING_MAX_BOXES_PER_FRAME)", r.frame),
            ));
        }
    }
    let mut seq = Sequence::new(name, width, height, frame_count, fps);
    if let Some(i) = info {
        seq.media = MediaRef::ImageFolder { path: i.im_dir.clone() };
    }
    let image = seq.image_rect();
    let visibility_column = benchmark.is_some_and(MotBenchmark::has_classes);
    for (id, mut list) in by_id {
        list.sort_by_key(|r| r.frame);
        if let Some(w) = list.windows(2).find(|w| w[0].frame == w[1].frame) {
            return Err(FormatError::at(path, w[1].line, None, format!("id {id} has two boxes in frame {} (the other on line {})", w[1].frame, w[0].line)));
        }
        let mut keyframes = Vec::with_capacity(list.len() + 1);
        for (i, r) in list.iter().enumerate() {
            if !r.bbox.is_valid() {
                return Err(FormatError::at(path, r.line, None, format!("box {}x{} needs a positive width and height", r.bbox.w, r.bbox.h)));
            }
            let source = if is_gt { Source::Imported } else { Source::Detector { model: "mot".into(), score: r.conf } };
            let occluded = r.visibility().is_some_and(|v| visibility_column && v < occluded_below(&r.bbox, &image));
            // (A box wholly off the image has visibility 0 either way: it reads as not occluded.)
            keyframes.push(Keyframe { frame: r.frame - 1, bbox: r.bbox, occluded, outside: false, source });
            if list.get(i + 1).is_some_and(|n| n.frame > r.frame + 1) {
                keyframes.push(Keyframe::outside(r.frame, r.bbox));
            }
        }
        let person = seq.person_entry(id as PersonId);
        *person.track_slot(target) = Some(Track { keyframes });
    }
    Ok(MotImport { sequence: seq, skipped, benchmark, detected })
}

/// Visibility written for a box: the share of it inside the image, halved when occluded.
/// The importer inverts it (below 3/4 of the in-image share means occluded).
pub fn visibility(bbox: &BBox, image: &BBox, occluded: bool) -> f64 {
    let inside = bbox.fraction_inside(image);
    if occluded { inside * 0.5 } else { inside }
}

fn occluded_below(bbox: &BBox, image: &BBox) -> f64 {
    bbox.fraction_inside(image) * 0.75
}

/// gt.txt text of one target of a sequence: a row for every frame where the target is present.
pub fn gt_text(seq: &Sequence, target: Target) -> String {
    let image = seq.image_rect();
    let mut rows: Vec<(u32, PersonId, BBox, f64)> = Vec::new();
    for p in &seq.persons {
        if let Some(t) = p.track(target) {
            rows.extend(t.boxes().map(|b| (b.frame, p.id, b.bbox, visibility(&b.bbox, &image, b.occluded))));
        }
    }
    rows.sort_by_key(|r| (r.0, r.1));
    let mut out = String::with_capacity(rows.len() * 48);
    for (frame, id, b, vis) in rows {
        let _ = writeln!(out, "{},{},{:.2},{:.2},{:.2},{:.2},1,1,{:.6}", frame + 1, id, b.x, b.y, b.w, b.h, vis);
    }
    out
}

/// What an export wrote, for the CLI's summary and the outside checks.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct ExportCounts {
    pub sequences: usize,
    pub tracks: usize,
    pub boxes: usize,
}

/// Write the TrackEval GT layout: `out/<bench>-{body,face}/<seq>/{gt/gt.txt,seqinfo.ini}` and
/// `out/seqmaps/<bench>-{body,face}.txt`. Each file is written atomically, and only below `out`:
/// folder names are the sequences' names made safe ([`crate::names`]), which the seqmap lists
/// (TrackEval finds the folders by it); `seqinfo.ini` keeps the name itself.
pub fn export(ds: &Dataset, out: &Path, bench: &str) -> std::io::Result<ExportCounts> {
    let mut counts = ExportCounts::default();
    let root = crate::names::OutputRoot::create(out)?;
    let folders = crate::names::unique_components(ds.sequences.iter().map(|s| s.name.as_str()));
    for target in Target::ALL {
        let split = crate::names::component(&format!("{bench}-{target}"));
        let mut seqmap = String::from("name\n");
        for (seq, folder) in ds.sequences.iter().zip(&folders) {
            let text = gt_text(seq, target);
            counts.boxes += text.lines().count();
            counts.tracks += seq.persons.iter().filter(|p| p.track(target).is_some_and(|t| t.present_frames() > 0)).count();
            super::write_file(&root.file(&[&split, folder, "gt", "gt.txt"])?, text.as_bytes())?;
            super::write_file(&root.file(&[&split, folder, "seqinfo.ini"])?, SeqInfo::of(seq).to_ini().as_bytes())?;
            seqmap.push_str(folder);
            seqmap.push('\n');
        }
        super::write_file(&root.file(&["seqmaps", &format!("{split}.txt")])?, seqmap.as_bytes())?;
    }
    counts.sequences = ds.sequences.len();
    Ok(counts)
}

/// The results layout a tracker writes: `frame,id,left,top,width,height,conf,-1,-1,-1`.
pub fn results_text(rows: &[(u32, i64, BBox, f64)]) -> String {
    let mut out = String::with_capacity(rows.len() * 96);
    let mut itoa = itoa::Buffer::new();
    for (frame, id, b, conf) in rows {
        out.push_str(itoa.format(*frame));
        out.push(',');
        out.push_str(itoa.format(*id));
        for v in [b.x, b.y, b.w, b.h, *conf] {
            out.push(',');
            push_f64(&mut out, v);
        }
        out.push_str(",-1,-1,-1\n");
    }
    out
}

/// Append `v` as `format!("{v}")` lays it out — the fewest digits that read back to `v`,
/// never an exponent — much faster (docs/benchmarks.md): zmij finds the digits, this lays them out. Where two
/// such digit strings lie equally near `v` the two may pick differently in the last digit.
pub fn push_f64(out: &mut String, v: f64) {
    if !v.is_finite() {
        out.push_str(&v.to_string());
        return;
    }
    let mut buffer = zmij::Buffer::new();
    let s = buffer.format_finite(v);
    let Some(e) = s.find('e') else {
        // zmij writes `1.0` where Rust writes `1`.
        out.push_str(s.strip_suffix(".0").unwrap_or(s));
        return;
    };
    let exp: i32 = s[e + 1..].parse().expect("zmij writes a decimal exponent");
    let mantissa = &s[..e];
    let (negative, mantissa) = mantissa.strip_prefix('-').map_or((false, mantissa), |m| (true, m));
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = whole.len() + fraction.len();
    // Where the decimal point falls among the digits.
    let point = whole.len() as i32 + exp;
    if negative {
        out.push('-');
    }
    let all = whole.chars().chain(fraction.chars());
    if point <= 0 {
        out.push_str("0.");
        out.extend(std::iter::repeat_n('0', (-point) as usize));
        out.extend(all);
    } else if point as usize >= digits {
        out.extend(all);
        out.extend(std::iter::repeat_n('0', point as usize - digits));
    } else {
        let mut all = all;
        out.extend(all.by_ref().take(point as usize));
        out.push('.');
        out.extend(all);
    }
}

#[cfg(test)]
mod parallel_tests {
    use super::*;

    // A shorthand of the builder for the cases below.
    fn parse_bytes_by(bytes: &[u8], p: &Path, reading: Reading) -> Result<Vec<MotRow>, FormatError> {
        MotReader::new(reading).parse(bytes, p)
    }

    /// Over 4 MB, so `parse` takes the two-thread path.
    fn long_file() -> String {
        (0..200_000).map(|i| format!("{},{},10.5,20.25,30,40,0.9,1,1\n", i / 4 + 1, i % 4 + 1)).collect()
    }

    #[test]
    fn two_halves_give_the_rows_and_line_numbers_of_one_pass() {
        let text = long_file();
        assert!(text.len() > 4 << 20);
        let p = Path::new("long.txt");
        let halves = MotReader::footing().parse::<MotRow>(text.as_bytes(), p).unwrap();
        let one = parse_lines(text.as_bytes(), 0, p, Reading::Footing).unwrap();
        assert_eq!(halves, one);
        assert_eq!(halves.last().unwrap().line, 200_000);
    }

    #[test]
    fn an_error_in_either_half_names_its_own_line() {
        let p = Path::new("long.txt");
        for bad_line in [3usize, 150_000, 199_999] {
            let mut lines: Vec<String> = long_file().lines().map(str::to_string).collect();
            lines[bad_line - 1] = "1,1,x,2,3,4".into();
            lines[199_999] = "1,1,y,2,3,4".into();
            let text = lines.join("\n");
            let err = MotReader::footing().parse::<MotRow>(text.as_bytes(), p).unwrap_err().to_string();
            assert!(err.contains(&format!("long.txt:{bad_line}:")) && err.contains("'x' is not a number"), "{err}");
        }
    }

    /// A file read in pieces gives the rows, line numbers and errors of the whole file read
    /// at once: lines cross the pieces' ends, CR LF ends split nowhere, a line longer than a
    /// piece, no newline at the end, and errors in the first and in a later piece.
    #[test]
    fn pieces_give_the_rows_and_errors_of_the_whole_file() {
        let dir = tempfile::tempdir().unwrap();
        let long: String = (0..40_000).map(|k| format!(",{k}.5")).collect();
        let mut text: String = (0..30_000).map(|i| format!("{},{},10.5,20.25,30,40,0.9,1,1\r\n", i / 4 + 1, i % 4 + 1)).collect();
        text.push_str(&format!("7,1,1,2,3,4,1{long}\n"));
        text.push_str("8,2,1,2,3,4,1");
        let path = dir.path().join("pieces.txt");
        std::fs::write(&path, &text).unwrap();
        let reading = Reading::TrackEvalFolder { min_columns: 7 };
        let pieces = MotReader::new(reading).in_pieces().read::<MotRow>(&path).unwrap();
        assert_eq!(pieces, parse_bytes_by(text.as_bytes(), &path, reading).unwrap());
        assert_eq!((pieces.len(), pieces.last().unwrap().line, pieces[30_000].tail.len()), (30_002, 30_002, 40_000));
        for bad_line in [2usize, 29_999] {
            let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
            lines[bad_line - 1] = "1,1,x,2,3,4,1\n";
            std::fs::write(&path, lines.concat()).unwrap();
            let err = MotReader::new(reading).in_pieces().read::<MotRow>(&path).unwrap_err().to_string();
            assert!(err.contains(&format!("pieces.txt:{bad_line}:")) && err.contains("'x' is not a number"), "{err}");
        }
    }

    /// The evaluation's compact rows hold what Footing's rows hold of the same lines: no
    /// confidence is 1, no class is NaN; errors are the same.
    #[test]
    fn box_rows_are_the_columns_of_mot_rows() {
        let text = "1,2,3.5,-4.25,5,6\n2,-3,1,2,3,4,0.5\n3,4.0,1,2,3,4,0,7\n4,5,1,2,3,4,1,1,0.25,-1\n5,6, 1 ,2,3,4,1,2.5,1,2,3,4\n";
        let p = Path::new("t.txt");
        let (full, boxes): (Vec<MotRow>, Vec<BoxRow>) =
            (MotReader::new(Reading::TrackEval).parse(text.as_bytes(), p).unwrap(), MotReader::new(Reading::TrackEval).parse(text.as_bytes(), p).unwrap());
        assert_eq!(full.len(), 5);
        for (m, b) in full.iter().zip(&boxes) {
            assert_eq!((m.frame, m.id, m.line as u32, [m.bbox.x, m.bbox.y, m.bbox.w, m.bbox.h], m.conf), (b.frame, b.id, b.line, b.bbox, b.conf));
            assert_eq!(m.class().map(f64::to_bits), (!b.class.is_nan()).then_some(b.class.to_bits()));
        }
        let bad = "1,2,3,4,5\n";
        assert_eq!(
            MotReader::new(Reading::TrackEval).parse::<MotRow>(bad.as_bytes(), p).unwrap_err().to_string(),
            MotReader::new(Reading::TrackEval).parse::<BoxRow>(bad.as_bytes(), p).unwrap_err().to_string()
        );
    }
}

#[cfg(test)]
mod fast_path_tests {
    use super::*;

    // Shorthands of the builder for the many cases below.
    fn parse(text: &str, p: &Path) -> Result<Vec<MotRow>, FormatError> {
        MotReader::footing().parse(text.as_bytes(), p)
    }
    fn parse_bytes_by(bytes: &[u8], p: &Path, reading: Reading) -> Result<Vec<MotRow>, FormatError> {
        MotReader::new(reading).parse(bytes, p)
    }

    #[test]
    fn trackevals_reading_truncates_fractional_frames_and_ids_footings_refuses_them() {
        let text = "1.0,7.25,1,2,3,4\n2.9,-3.5,1,2,3,4\n";
        let rows = parse_bytes_by(text.as_bytes(), Path::new("t.txt"), Reading::TrackEval).unwrap();
        assert_eq!(rows.iter().map(|r| (r.frame, r.id)).collect::<Vec<_>>(), [(1, 7), (2, -3)]);
        let err = parse(text, Path::new("t.txt")).unwrap_err().to_string();
        assert!(err.contains("t.txt:1") && err.contains("id 7.25 is not a whole number"), "{err}");
        // `int(float("0.5"))` is frame 0, which TrackEval refuses too.
        assert!(parse_bytes_by(b"0.5,1,1,2,3,4\n", Path::new("t.txt"), Reading::TrackEval).is_err());
    }

    /// TrackEval's reader takes `;` as commas (its `csv.Sniffer`); Footing's, as Datumaro's, refuses it.
    #[test]
    fn semicolons_separate_columns_for_trackevals_reading_only() {
        let p = Path::new("t.txt");
        let semicolons = "1;2;3.5;4;5;6;0.9\n2; 3; 1; 2; 3; 4; 1;\n";
        assert_eq!(parse_bytes_by(semicolons.as_bytes(), p, Reading::TrackEval).unwrap(), parse("1,2,3.5,4,5,6,0.9\n2,3,1,2,3,4,1\n", p).unwrap());
        assert!(parse(semicolons, p).is_err());
    }

    /// What stops TrackEval's reader stops the folder mode's, naming the line; Footing's own
    /// reading and the pair mode's skip blank and `#` lines and default the confidence.
    #[test]
    fn the_folder_reading_refuses_what_trackeval_cannot_read() {
        let p = Path::new("t.txt");
        let tracker = Reading::TrackEvalFolder { min_columns: 7 };
        let cases = [
            ("1,1,1,2,3,4,1\n\n2,1,1,2,3,4,1\n", "t.txt:2", "a blank line"),
            ("# made by hand\n1,1,1,2,3,4,1\n", "t.txt:1", "comment"),
            ("1,1,1,2,3,4,1\n2,1,1,2,3,4\n", "t.txt:2", "6 columns: TrackEval needs at least 7"),
        ];
        for (text, at, why) in cases {
            let err = parse_bytes_by(text.as_bytes(), p, tracker).unwrap_err().to_string();
            assert!(err.contains(at) && err.contains(why), "{err}");
            assert!(parse_bytes_by(text.as_bytes(), p, Reading::TrackEval).is_ok());
        }
        let gt = Reading::TrackEvalFolder { min_columns: 8 };
        let err = parse_bytes_by(b"1,1,1,2,3,4,1\n", p, gt).unwrap_err().to_string();
        assert!(err.contains("needs at least 8 in ground truth"), "{err}");
    }
    use proptest::prelude::*;

    proptest! {
        /// Any finite double, tiny or huge: it reads back exactly, laid out as Rust's `{}`
        /// with as many characters.
        #[test]
        fn floats_print_as_display_prints_them(bits in any::<u64>(), small in -1.0e7f64..1.0e7) {
            for v in [f64::from_bits(bits), small, small.round(), small / 1e9] {
                if v.is_finite() {
                    let mut s = String::new();
                    push_f64(&mut s, v);
                    let display = format!("{v}");
                    prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{}", s);
                    prop_assert_eq!(s.len(), display.len(), "{} vs {}", s, display);
                    prop_assert!(!s.contains('e'));
                }
            }
        }

        /// The casts that replace `fract`/`trunc` decide as they do, for any double.
        #[test]
        fn whole_number_tests_by_cast_equal_fract(bits in any::<u64>(), small in -1.0e7f64..1.0e7) {
            for v in [f64::from_bits(bits), small, small.round(), small / 1e9, -0.0, 2f64.powi(52) - 0.5, 2f64.powi(63), f64::INFINITY, f64::NAN] {
                prop_assert_eq!(is_whole(v), v.fract() == 0.0, "{}", v);
                prop_assert_eq!(v > -1.0 && v < 1.0, v.trunc() == 0.0, "{}", v);
                prop_assert_eq!(v as i64, v.trunc() as i64, "{}", v);
            }
        }
    }

    #[test]
    fn edge_values_print_as_display_prints_them() {
        for v in [0.0, -0.0, 1.0, -1.0, 100.0, 1e21, 1e22, 1.5e-7, 5e-324, f64::MAX, f64::MIN_POSITIVE, 123456789012345680.0, 0.1, 447.4205017089844] {
            let mut s = String::new();
            push_f64(&mut s, v);
            assert_eq!(s, format!("{v}"));
        }
    }

    /// What the general reader makes of a line (`None`: no row or an error).
    fn slowly(line: &str) -> Option<Vec<f64>> {
        let mut v = Vec::new();
        match fields_slowly(line, 1, Path::new("t.txt"), Reading::Footing, &mut v) {
            Ok(true) => Some(v),
            _ => None,
        }
    }

    fn fast(line: &str) -> Option<Vec<f64>> {
        let mut v = Vec::new();
        let next = number_fields(line.as_bytes(), 0, &mut v)?;
        assert_eq!(next, line.len(), "{line}: the whole line is read");
        Some(v)
    }

    fn same_bits(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    #[test]
    fn the_fast_path_takes_only_what_it_reads_exactly() {
        for line in [
            "1,2,3.5,-4.25,5,6,1,-1,-1",
            " 1 , 2,3,4,5,6 ",
            "1,2,3,4,5,6,",
            "7,0.0,-0,1.000000000000000001,2,3",
            "1,2,3,4,5,6\t",
            "1,0.0,1098.0538330078123,437.79,38.2166748046875,-110.68978881835938",
            "12345678901234567890,1,1,1,1,1",
        ] {
            let (f, s) = (fast(line), slowly(line));
            assert!(same_bits(&f.clone().expect(line), &s.clone().unwrap()), "{line}: {f:?} vs {s:?}");
        }
        // What it leaves to the general reader, which reads or refuses them.
        for line in [
            "",
            "# header",
            "1 2 3 4 5 6",
            "1,2,3e2,4,5,6",
            "1,,3,4,5,6",
            "1,2,+3,4,5,6",
            "1,2,.5,4,5,6",
            "1,2,nan,4,5,6",
            "1,2,3,4,5,6,,",
            "1,2,3\u{a0},4,5,6",
        ] {
            assert_eq!(fast(line), None, "{line}");
        }
    }

    #[test]
    fn digits_read_eight_at_a_time_stop_where_one_at_a_time_would() {
        for text in ["0", "7", "12345678", "99999999", "123456789012", "00000009,", "3141592653589793238", "12.5", "1234567:", "12\u{e9}4", "1/", "42\n1"] {
            // Long padding after, so the eight-byte path is taken; and none, for the byte loop.
            for pad in ["", ",1,2,3,4,5,6,7,8"] {
                let buf = format!("{text}{pad}");
                let (mut m, mut n) = (0u64, 0usize);
                let end = read_digits(buf.as_bytes(), 0, &mut m, &mut n);
                let want = text.bytes().take_while(u8::is_ascii_digit).count();
                assert_eq!((end, n), (want, want), "{buf:?}");
                let value: u64 = text[..want].parse().unwrap_or(0);
                assert_eq!(m, value, "{buf:?}");
            }
        }
    }

    #[test]
    fn numbers_past_f64s_range_are_errors_and_blank_files_reserve_little() {
        let huge = format!("1,1,{},2,3,4", "9".repeat(400));
        let err = MotReader::footing().parse::<MotRow>(huge.as_bytes(), Path::new("t.txt")).unwrap_err().to_string();
        assert!(err.contains("t.txt:1") && err.contains("not a finite number"), "{err}");
        let blank = "\n".repeat(100_000);
        let rows = parse_lines::<MotRow>(blank.as_bytes(), 0, Path::new("t.txt"), Reading::Footing).unwrap();
        assert!(rows.is_empty() && rows.capacity() <= blank.len() / 11 + 1, "{}", rows.capacity());
    }

    #[test]
    fn lines_end_at_newline_or_crlf_as_str_lines_splits_them() {
        let text = "1,2,3,4,5,6\r\n2,3,4.5,5,6,7,\n\n# note\r\n3,4,123456789.123456789,6,7,8\n4,5,6,7,8,9";
        let rows = parse(text, Path::new("t.txt")).unwrap();
        let expected: Vec<(u32, usize)> = vec![(1, 1), (2, 2), (3, 5), (4, 6)];
        assert_eq!(rows.iter().map(|r| (r.frame, r.line)).collect::<Vec<_>>(), expected);
        assert_eq!(rows[1].bbox.x, 4.5);
        assert_eq!(rows[2].bbox.x, "123456789.123456789".parse::<f64>().unwrap());
        // A line that is not UTF-8 is an error naming it; the others are read.
        let mut bytes = b"1,2,3,4,5,6\n2,3,4,5,6,7\n# caf".to_vec();
        bytes.extend([0xe9, b'\n']);
        let err = MotReader::footing().parse::<MotRow>(&bytes, Path::new("t.txt")).unwrap_err().to_string();
        assert!(err.contains("t.txt:3") && err.contains("not UTF-8"), "{err}");
    }

    /// Whether the plain-shape reader reads `line` (followed by other lines, so that it has
    /// the slack it loads into) as the byte scanner does; `None` if it leaves the line to it.
    fn plain_as_bytes(line: &[u8]) -> Option<Vec<f64>> {
        let mut text = line.to_vec();
        text.extend(b"1,2,3,4,5,6\n".repeat(4));
        let (mut plain, mut bytes) = (Vec::new(), Vec::new());
        let next = scan::plain_line(&text, 0, &mut plain)?;
        assert_eq!(Some(next), number_fields(&text, 0, &mut bytes), "{}", String::from_utf8_lossy(line));
        assert!(same_bits(&plain, &bytes), "{}: {plain:?} vs {bytes:?}", String::from_utf8_lossy(line));
        Some(plain)
    }

    #[test]
    fn the_plain_reader_takes_the_lines_trackers_write() {
        for line in [
            "1,0.0,1098.0538330078123,437.7935485839844,38.2166748046875,110.68978881835938,1,-1,-1,-1\n",
            "1,1,912,484,97,109,0,7,1\r\n",
            "1,2,-3.5,4,5,6,\n",
            "7,-0,1234567.123456789012,0.000000000000001,5,6\n",
        ] {
            assert!(plain_as_bytes(line.as_bytes()).is_some(), "{line}");
        }
        // Left to the byte scanner: spaces, 8 digits before a dot, 16 after it, exponents,
        // a lone value, a blank line, a CR without LF.
        for line in ["1, 2,3,4,5,6\n", "1,12345678,3,4,5,6\n", "1,2,0.1234567890123456,4\n", "1,2e3,3\n", "5\n", "\n", "1,2\r3,4\n"] {
            assert_eq!(plain_as_bytes(line.as_bytes()), None, "{line}");
        }
        // The last lines of a text, within the slack, too.
        let mut v = Vec::new();
        assert_eq!(scan::plain_line(b"1,2,3,4,5,6\n", 0, &mut v), None);
    }

    proptest! {
        /// Lines of the plain shape and near it, one byte perhaps replaced: the plain reader
        /// gives the byte scanner's values and end, or leaves the line to it.
        #[test]
        fn plain_lines_read_as_the_byte_scanner_reads_them(
            line in "(-?[0-9]{1,9}(\\.[0-9]{1,18})?,){1,11}-?[0-9]{1,9}(\\.[0-9]{1,18})?,?\r?\n",
            junk in prop::option::of((any::<prop::sample::Index>(), prop::sample::select(vec![b' ', b'e', b'+', b'.', b'-', b',', b'\r', b'\t', b'x', 0xe9, b'\n']))),
        ) {
            let mut line = line.into_bytes();
            if let Some((at, byte)) = junk {
                let k = at.index(line.len());
                line[k] = byte;
            }
            plain_as_bytes(&line);
        }

        /// Any line of decimal numbers: the fast path either declines or gives std's bits.
        #[test]
        fn fast_numbers_equal_std(nums in prop::collection::vec((any::<bool>(), prop_oneof![0u64..100_000, 0u64..(1u64 << 54), 0u64..u64::MAX], 0usize..25, 0usize..4), 6..12), trailing in any::<bool>()) {
            let fields: Vec<String> = nums.iter().map(|&(neg, m, decimals, pad)| {
                let digits = m.to_string();
                let digits = if decimals > 0 { format!("{}.{:0>w$}", &digits[..digits.len().saturating_sub(decimals)], &digits[digits.len().saturating_sub(decimals)..], w = decimals) } else { digits };
                let digits = if digits.starts_with('.') { format!("0{digits}") } else { digits };
                format!("{}{}{}", " ".repeat(pad), if neg { "-" } else { "" }, digits)
            }).collect();
            let line = fields.join(",") + if trailing { "," } else { "" };
            if let Some(f) = fast(&line) {
                let s = slowly(&line).expect("std reads it");
                prop_assert!(same_bits(&f, &s), "{}: {:?} vs {:?}", line, f, s);
            }
        }
    }
}
