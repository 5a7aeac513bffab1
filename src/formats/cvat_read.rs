//! Reading CVAT for video 1.1 and CVAT for images 1.1 XML, following CVAT's own import rules:
//! only keyframes are kept (the rest re-interpolated), frame numbers are absolute
//! (`start_frame + i * step`), frames increase within a track, unknown labels or attributes are
//! refused with their line.

use std::collections::BTreeMap;
use std::path::Path;

use std::borrow::Cow;

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::model::{BBox, Keyframe, Person, PersonId, Sequence, Source, Target, Track};

use super::{FormatError, error::line_col};

#[derive(Clone, Default, PartialEq)]
struct Meta {
    name: Option<String>,
    size: Option<u32>,
    start_frame: u32,
    step: u32,
    width: Option<u32>,
    height: Option<u32>,
    labels: Vec<(String, usize)>,
}

#[derive(Clone)]
struct RawBox {
    frame: u32,
    keyframe: bool,
    outside: bool,
    occluded: bool,
    bbox: BBox,
    person_id: Option<u32>,
    track_id: Option<u32>,
    group_id: Option<u32>,
    label: Option<Target>,
    /// Byte offset of the element (lines are counted only for error messages).
    at: usize,
}

#[derive(Clone)]
struct RawTrack {
    label: Target,
    group_id: Option<u32>,
    /// Byte offset of the element (lines are counted only for error messages).
    at: usize,
    boxes: Vec<RawBox>,
}

struct Parser<'a> {
    text: &'a [u8],
    path: &'a Path,
}

impl Parser<'_> {
    fn line(&self, offset: usize) -> usize {
        line_col(self.text, offset).0
    }

    fn err(&self, offset: usize, message: impl Into<String>) -> FormatError {
        let (line, col) = line_col(self.text, offset);
        FormatError::at(self.path, line, Some(col), message)
    }

    /// The attributes of an element, borrowed from the input unless they hold entities.
    fn attrs<'b>(&self, e: &'b BytesStart, offset: usize) -> Result<Vec<(&'b str, Cow<'b, str>)>, FormatError> {
        let mut out: Vec<(&'b str, Cow<'b, str>)> = Vec::with_capacity(10);
        // quick-xml's own duplicate check allocates per element; ours compares the few keys.
        for a in e.attributes().with_checks(false) {
            let a = a.map_err(|x| self.err(offset, format!("bad attribute: {x}")))?;
            let key = std::str::from_utf8(a.key.into_inner()).map_err(|_| self.err(offset, "attribute name is not UTF-8"))?;
            if out.iter().any(|(k, _)| *k == key) {
                return Err(self.err(offset, format!("attribute '{key}' appears twice")));
            }
            let value = match a.value {
                Cow::Borrowed(b) if !b.contains(&b'&') => Cow::Borrowed(std::str::from_utf8(b).map_err(|_| self.err(offset, format!("value of '{key}' is not UTF-8")))?),
                _ => Cow::Owned(a.unescape_value().map_err(|x| self.err(offset, format!("bad value of '{key}': {x}")))?.into_owned()),
            };
            out.push((key, value));
        }
        Ok(out)
    }
}

type Attrs<'a> = [(&'a str, Cow<'a, str>)];

/// Element names without an allocation for the ones that repeat.
fn intern(name: &[u8]) -> Cow<'static, str> {
    match name {
        b"box" => Cow::Borrowed("box"),
        b"attribute" => Cow::Borrowed("attribute"),
        b"track" => Cow::Borrowed("track"),
        b"image" => Cow::Borrowed("image"),
        other => Cow::Owned(String::from_utf8_lossy(other).into_owned()),
    }
}

fn get<'v>(attrs: &'v Attrs<'_>, key: &str) -> Option<&'v str> {
    attrs.iter().find(|(k, _)| *k == key).map(|(_, v)| v.as_ref())
}

/// Parsed CVAT dump, before identities are assigned.
#[derive(Debug)]
pub struct Parsed {
    pub sequence: Sequence,
    pub mode_images: bool,
}

pub fn parse(text: &[u8], path: &Path) -> Result<Parsed, FormatError> {
    let p = Parser { text, path };
    if let Some(st) = parse_parallel(&p, PARALLEL_MIN_BYTES) {
        return finish(&p, st);
    }
    let mut st = Scan::start();
    scan(&p, &mut st, 0, text.len(), true)?;
    finish(&p, st)
}

/// Everything the scanner carries from one event to the next.
#[derive(Clone, Default)]
struct Scan {
    meta: Meta,
    stack: Vec<Cow<'static, str>>,
    tracks: Vec<RawTrack>,
    image_boxes: Vec<RawBox>,
    image_frame: Option<(u32, usize)>,
    images_seen: usize,
    image_size: Option<(u32, u32)>,
    current_box: Option<RawBox>,
    current_attr: Option<(&'static str, usize)>,
    saw_root: bool,
}

impl Scan {
    fn start() -> Self {
        Scan { meta: Meta { step: 1, ..Default::default() }, ..Default::default() }
    }

    /// Between two top-level elements: nothing half-read.
    fn at_top_level(&self) -> bool {
        self.stack.len() == 1 && self.current_box.is_none() && self.current_attr.is_none() && self.image_frame.is_none()
    }
}

/// Below this size one thread is quick enough.
const PARALLEL_MIN_BYTES: usize = 8 << 20;

/// The offset of the first `<track` start tag at or after `from`.
fn track_tag(text: &[u8], from: usize) -> Option<usize> {
    let mut at = from;
    while let Some(i) = memchr::memmem::find(&text[at..], b"<track") {
        let pos = at + i;
        match text.get(pos + 6) {
            Some(c) if c.is_ascii_whitespace() || *c == b'>' || *c == b'/' => return Some(pos),
            _ => at = pos + 6,
        }
    }
    None
}

/// A long CVAT for video file parsed as two halves on two threads: the header first, then the
/// tracks before and after a `<track>` tag near the middle. Only when that split is safe (no
/// comments, CDATA or declarations in the body, header before the tracks); any error or doubt
/// returns `None` and the caller parses sequentially, so messages stay exactly the same.
fn parse_parallel(p: &Parser, min_bytes: usize) -> Option<Scan> {
    let text = p.text;
    if text.len() < min_bytes {
        return None;
    }
    let first = track_tag(text, 0)?;
    let body = &text[first..];
    if [&b"<!--"[..], b"<![CDATA[", b"<!", b"<meta", b"<?"].iter().any(|pat| memchr::memmem::find(body, pat).is_some()) {
        return None;
    }
    let mid = track_tag(text, first + (text.len() - first) / 2)?;
    let mut head = Scan::start();
    scan(p, &mut head, 0, first, true).ok()?;
    if !head.at_top_level() || head.stack[0] != "annotations" || !head.tracks.is_empty() || head.images_seen > 0 {
        return None;
    }
    let header_meta = head.meta.clone();
    let (mut a, mut b) = (head.clone(), head);
    let (ra, rb) = std::thread::scope(|s| {
        let first_half = s.spawn(|| scan(p, &mut a, first, mid, true));
        let rb = scan(p, &mut b, mid, text.len(), false);
        (first_half.join(), rb)
    });
    ra.ok()?.ok()?;
    rb.ok()?;
    // Task or job settings after the first track (a `<job>` between tracks) change how later
    // boxes read: only one pass sees them in order.
    if !a.at_top_level() || a.meta != header_meta || b.meta != header_meta {
        return None;
    }
    a.tracks.append(&mut b.tracks);
    a.image_boxes.append(&mut b.image_boxes);
    a.images_seen += b.images_seen;
    a.image_size = a.image_size.or(b.image_size);
    a.stack = b.stack;
    a.current_box = b.current_box;
    a.current_attr = b.current_attr;
    a.image_frame = b.image_frame;
    Some(a)
}

/// Read the events of `text[start..end]` into `st`. `quick_xml_checks_ends`: let quick-xml check
/// end names (it must have seen the start tags, so not for a scan starting mid-document).
fn scan(p: &Parser, st: &mut Scan, start: usize, end: usize, quick_xml_checks_ends: bool) -> Result<(), FormatError> {
    let text = p.text;
    let mut reader = Reader::from_reader(&text[start..end]);
    reader.config_mut().trim_text(true);
    reader.config_mut().check_end_names = quick_xml_checks_ends;
    reader.config_mut().allow_unmatched_ends = !quick_xml_checks_ends;
    loop {
        // Where the next markup starts (the reader skips the whitespace before it).
        let mut offset = start + reader.buffer_position() as usize;
        while text.get(offset).is_some_and(u8::is_ascii_whitespace) {
            offset += 1;
        }
        // Reading from the slice borrows events instead of copying each one into a buffer.
        let event = reader.read_event().map_err(|e| {
            let at = start + reader.error_position() as usize;
            p.err(at, format!("broken XML: {e}"))
        })?;
        let is_empty = matches!(event, Event::Empty(_));
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                if !quick_xml_checks_ends {
                    utf8_name(p, e.name().as_ref(), offset)?;
                }
                let name = intern(e.name().as_ref());
                let parent = st.stack.last().map(|c| c.as_ref());
                match (parent, name.as_ref()) {
                    (None, "annotations") => st.saw_root = true,
                    (None, other) => return Err(p.err(offset, format!("root element is <{other}>, expected <annotations>"))),
                    (Some("annotations"), "track") => {
                        let a = p.attrs(e, offset)?;
                        let label = parse_label(p, get(&a, "label"), offset)?;
                        let group_id = opt_u32(p, &a, "group_id", offset)?.filter(|g| *g != 0);
                        st.tracks.push(RawTrack { label, group_id, at: offset, boxes: Vec::new() });
                    }
                    (Some("annotations"), "image") => {
                        let a = p.attrs(e, offset)?;
                        let id = req_u32(p, &a, "id", offset)?;
                        let frame = st.meta.relative(p, id, offset)?;
                        if let (Some(w), Some(h)) = (opt_u32(p, &a, "width", offset)?, opt_u32(p, &a, "height", offset)?) {
                            st.image_size.get_or_insert((w, h));
                        }
                        st.images_seen += 1;
                        st.image_frame = Some((frame, offset));
                    }
                    (Some("track"), "box") => {
                        let a = p.attrs(e, offset)?;
                        let abs = req_u32(p, &a, "frame", offset)?;
                        let frame = st.meta.relative(p, abs, offset)?;
                        let keyframe = flag(p, &a, "keyframe", offset)?
                            .ok_or_else(|| p.err(offset, "<box> in a track needs keyframe=\"0|1\""))?;
                        st.current_box = Some(RawBox {
                            frame,
                            keyframe,
                            outside: flag(p, &a, "outside", offset)?.unwrap_or(false),
                            occluded: flag(p, &a, "occluded", offset)?.unwrap_or(false),
                            bbox: corners(p, &a, offset)?,
                            person_id: None,
                            track_id: None,
                            group_id: None,
                            label: None,
                            at: offset,
                        });
                    }
                    (Some("image"), "box") => {
                        let a = p.attrs(e, offset)?;
                        let Some((frame, _)) = st.image_frame else {
                            return Err(p.err(offset, "<box> inside an <image> that is not directly under <annotations>"));
                        };
                        st.current_box = Some(RawBox {
                            frame,
                            keyframe: true,
                            outside: false,
                            occluded: flag(p, &a, "occluded", offset)?.unwrap_or(false),
                            bbox: corners(p, &a, offset)?,
                            person_id: None,
                            track_id: None,
                            group_id: opt_u32(p, &a, "group_id", offset)?.filter(|g| *g != 0),
                            label: Some(parse_label(p, get(&a, "label"), offset)?),
                            at: offset,
                        });
                    }
                    (Some("track" | "image"), other @ ("polygon" | "polyline" | "points" | "ellipse" | "cuboid" | "mask" | "skeleton" | "tag")) => {
                        return Err(p.err(offset, format!("<{other}> is not supported: Footing reads rectangles (<box>) only")));
                    }
                    (Some("box"), "attribute") => {
                        let a = p.attrs(e, offset)?;
                        let n = get(&a, "name").ok_or_else(|| p.err(offset, "<attribute> without name"))?;
                        let n: &'static str = match n {
                            "person_id" => "person_id",
                            "track_id" => "track_id",
                            _ => return Err(p.err(offset, format!("unknown attribute '{n}' (Footing knows person_id and track_id)"))),
                        };
                        st.current_attr = Some((n, offset));
                    }
                    _ => {}
                }
                if is_empty {
                    close(p, &name, &mut st.current_box, &mut st.tracks, &mut st.image_boxes, &mut st.image_frame, offset)?;
                    if name == "attribute" {
                        if let Some((n, at)) = st.current_attr.take() {
                            return Err(p.err(at, format!("attribute '{n}' has no value")));
                        }
                    }
                } else {
                    st.stack.push(name);
                }
            }
            Event::Text(t) => {
                let value = t.unescape().map_err(|e| p.err(offset, format!("bad text: {e}")))?;
                let n = st.stack.len();
                let up = |i: usize| n.checked_sub(i).map_or("", |j| st.stack[j].as_ref());
                match (up(3), up(2), up(1)) {
                    (_, "task" | "job", "name") => st.meta.name = Some(value.into_owned()),
                    (_, "task" | "job", "size") => st.meta.size = Some(num(p, "size", &value, offset)?),
                    (_, "task" | "job", "start_frame") => st.meta.start_frame = num(p, "start_frame", &value, offset)?,
                    (_, "task" | "job", "frame_filter") => st.meta.step = parse_step(p, &value, offset)?,
                    (_, "original_size", "width") => st.meta.width = Some(num(p, "width", &value, offset)?),
                    (_, "original_size", "height") => st.meta.height = Some(num(p, "height", &value, offset)?),
                    ("labels", "label", "name") => st.meta.labels.push((value.into_owned(), offset)),
                    (_, "box", "attribute") => {
                        // Text split in two (a comment or CDATA inside) or an attribute of a box
                        // that did not open inside a track or image: both are malformed.
                        let (Some((n, at)), Some(b)) = (st.current_attr.take(), st.current_box.as_mut()) else {
                            return Err(p.err(offset, "unexpected text: an <attribute> value must be one number inside a <box> of a <track> or <image>"));
                        };
                        let v = num(p, n, &value, at)?;
                        match n {
                            "person_id" => b.person_id = Some(v),
                            _ => b.track_id = Some(v),
                        }
                    }
                    _ => {}
                }
            }
            Event::End(e) => {
                if !quick_xml_checks_ends {
                    utf8_name(p, e.name().as_ref(), offset)?;
                }
                let name = intern(e.name().as_ref());
                // A scan that starts mid-document checks end names itself (see `parse_parallel`).
                if !quick_xml_checks_ends && st.stack.last() != Some(&name) {
                    return Err(p.err(offset, format!("</{name}> does not close <{}>", st.stack.last().map_or("", |s| s.as_ref()))));
                }
                st.stack.pop();
                if name == "labels" {
                    if let Some((l, at)) = st.meta.labels.iter().find(|(l, _)| Target::parse(l).is_none()) {
                        return Err(p.err(*at, format!("unknown label '{l}' (Footing knows body and face)")));
                    }
                }
                if name == "attribute" {
                    if let Some((n, at)) = st.current_attr.take() {
                        return Err(p.err(at, format!("attribute '{n}' has no value")));
                    }
                }
                close(p, &name, &mut st.current_box, &mut st.tracks, &mut st.image_boxes, &mut st.image_frame, offset)?;
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(())
}

/// A scan that checks end names itself compares text, so it takes only names that are text (any
/// error sends the file back to one pass, which reports quick-xml's own message).
fn utf8_name(p: &Parser, name: &[u8], offset: usize) -> Result<(), FormatError> {
    std::str::from_utf8(name).map(|_| ()).map_err(|_| p.err(offset, "element name is not UTF-8"))
}

/// After the last event: the checks on the whole file, then the sequence.
fn finish(p: &Parser, st: Scan) -> Result<Parsed, FormatError> {
    if !st.saw_root {
        return Err(FormatError::file(p.path, "no <annotations> element: not a CVAT XML file"));
    }
    if let Some(open) = st.stack.last() {
        return Err(p.err(p.text.len(), format!("file ends inside <{open}>: truncated?")));
    }
    let mode_images = st.tracks.is_empty() && st.images_seen > 0;
    let max_frame = st.tracks.iter().flat_map(|t| t.boxes.iter()).chain(&st.image_boxes).map(|b| b.frame + 1).max().unwrap_or(0);
    let frame_count = st.meta.size.unwrap_or(max_frame.max(st.images_seen as u32));
    let (width, height) = match (st.meta.width, st.meta.height, st.image_size) {
        (Some(w), Some(h), _) => (w, h),
        (_, _, Some(wh)) => wh,
        _ => {
            let all = st.tracks.iter().flat_map(|t| t.boxes.iter()).chain(&st.image_boxes);
            let w = all.clone().map(|b| b.bbox.right()).fold(1.0f64, f64::max).ceil() as u32;
            let h = all.map(|b| b.bbox.bottom()).fold(1.0f64, f64::max).ceil() as u32;
            (w, h)
        }
    };
    let name = st.meta.name.clone().unwrap_or_else(|| {
        p.path.file_stem().map_or_else(|| "sequence".into(), |s| s.to_string_lossy().into_owned())
    });
    let mut seq = Sequence::new(name, width, height, frame_count, 25.0);
    if mode_images {
        assemble_images(p, &mut seq, st.image_boxes)?;
    } else {
        assemble_tracks(p, &mut seq, st.tracks)?;
    }
    Ok(Parsed { sequence: seq, mode_images })
}

fn close(
    p: &Parser,
    name: &str,
    current_box: &mut Option<RawBox>,
    tracks: &mut [RawTrack],
    image_boxes: &mut Vec<RawBox>,
    image_frame: &mut Option<(u32, usize)>,
    offset: usize,
) -> Result<(), FormatError> {
    match name {
        "box" => {
            let Some(b) = current_box.take() else {
                return Err(p.err(offset, "<box> outside a <track> or <image>"));
            };
            match (tracks.last_mut(), b.label) {
                (_, Some(_)) => image_boxes.push(b),
                (Some(t), None) => {
                    if let Some(prev) = t.boxes.last().filter(|prev| prev.frame >= b.frame) {
                        return Err(p.err(
                            offset,
                            format!("frame {} after frame {} (line {}): frames must increase within a track", b.frame, prev.frame, p.line(prev.at)),
                        ));
                    }
                    t.boxes.push(b);
                }
                (None, None) => return Err(p.err(offset, "<box> outside a <track> or <image>")),
            }
        }
        "image" => *image_frame = None,
        _ => {}
    }
    Ok(())
}

impl Meta {
    /// CVAT's rel_frame_id: absolute frame number to 0-based index in the task.
    fn relative(&self, p: &Parser, abs: u32, offset: usize) -> Result<u32, FormatError> {
        let unknown = || {
            p.err(offset, format!("unknown frame {abs} (task frames are start_frame {} + i·{}, i < {})", self.start_frame, self.step, self.size.map_or("?".into(), |s| s.to_string())))
        };
        let d = abs.checked_sub(self.start_frame).ok_or_else(unknown)?;
        if d % self.step != 0 {
            return Err(unknown());
        }
        let rel = d / self.step;
        if self.size.is_some_and(|s| rel >= s) {
            return Err(unknown());
        }
        Ok(rel)
    }
}

fn parse_step(p: &Parser, value: &str, offset: usize) -> Result<u32, FormatError> {
    let v = value.trim();
    if v.is_empty() {
        return Ok(1);
    }
    let rest = v.strip_prefix("step").map(str::trim_start).and_then(|r| r.strip_prefix('='));
    rest.and_then(|r| r.trim().parse::<u32>().ok())
        .filter(|s| *s >= 1)
        .ok_or_else(|| p.err(offset, format!("frame_filter '{v}' is not 'step=N' with N ≥ 1")))
}

fn parse_label(p: &Parser, label: Option<&str>, offset: usize) -> Result<Target, FormatError> {
    let l = label.ok_or_else(|| p.err(offset, "missing label"))?;
    Target::parse(l).ok_or_else(|| p.err(offset, format!("unknown label '{l}' (Footing knows body and face)")))
}

fn num<T: std::str::FromStr>(p: &Parser, what: &str, value: &str, offset: usize) -> Result<T, FormatError> {
    value.trim().parse().map_err(|_| p.err(offset, format!("{what}: '{value}' is not a valid number")))
}

fn req_u32(p: &Parser, a: &Attrs<'_>, key: &str, offset: usize) -> Result<u32, FormatError> {
    let v = get(a, key).ok_or_else(|| p.err(offset, format!("missing attribute '{key}'")))?;
    num(p, key, v, offset)
}

fn opt_u32(p: &Parser, a: &Attrs<'_>, key: &str, offset: usize) -> Result<Option<u32>, FormatError> {
    get(a, key).map(|v| num(p, key, v, offset)).transpose()
}

fn flag(p: &Parser, a: &Attrs<'_>, key: &str, offset: usize) -> Result<Option<bool>, FormatError> {
    match get(a, key) {
        None => Ok(None),
        Some("0") => Ok(Some(false)),
        Some("1") => Ok(Some(true)),
        Some(v) => Err(p.err(offset, format!("{key}=\"{v}\": expected 0 or 1"))),
    }
}

fn corners(p: &Parser, a: &Attrs<'_>, offset: usize) -> Result<BBox, FormatError> {
    let mut c = [0.0f64; 4];
    for (slot, key) in c.iter_mut().zip(["xtl", "ytl", "xbr", "ybr"]) {
        let v = get(a, key).ok_or_else(|| p.err(offset, format!("<box> without '{key}'")))?;
        *slot = num::<f64>(p, key, v, offset)?;
        if !slot.is_finite() {
            return Err(p.err(offset, format!("{key}=\"{v}\" is not finite")));
        }
    }
    if let Some(r) = get(a, "rotation").and_then(|r| r.parse::<f64>().ok()).filter(|r| *r != 0.0) {
        return Err(p.err(offset, format!("rotated box ({r}°): Footing boxes are axis-aligned")));
    }
    let b = BBox::new(c[0], c[1], c[2] - c[0], c[3] - c[1]);
    if !b.is_valid() {
        return Err(p.err(offset, format!("box with xbr ≤ xtl or ybr ≤ ytl ({} {} {} {})", c[0], c[1], c[2], c[3])));
    }
    Ok(b)
}

/// Identity of a track or box: its `person_id` attribute, else its group, else a fresh id.
fn identities(explicit: &[Option<u32>]) -> Vec<PersonId> {
    let mut next = explicit.iter().flatten().max().map_or(1, |m| m + 1);
    explicit
        .iter()
        .map(|e| {
            e.unwrap_or_else(|| {
                next += 1;
                next - 1
            })
        })
        .collect()
}

fn assemble_tracks(p: &Parser, seq: &mut Sequence, tracks: Vec<RawTrack>) -> Result<(), FormatError> {
    let mut explicit = Vec::with_capacity(tracks.len());
    for t in &tracks {
        let mut id = None;
        for b in &t.boxes {
            match (id, b.person_id) {
                (Some(a), Some(x)) if a != x => {
                    return Err(FormatError::at(p.path, p.line(b.at), None, format!("person_id {x} differs from {a} earlier in the same track")));
                }
                (None, Some(x)) => id = Some(x),
                _ => {}
            }
        }
        explicit.push(id.or(t.group_id));
    }
    let ids = identities(&explicit);
    let mut parts: BTreeMap<(PersonId, Target), Vec<(Track, usize)>> = BTreeMap::new();
    for (t, id) in tracks.into_iter().zip(ids) {
        if !t.boxes.iter().any(|b| b.keyframe) {
            return Err(FormatError::at(p.path, p.line(t.at), None, "track without any keyframe"));
        }
        let mut keyframes: Vec<Keyframe> = t
            .boxes
            .iter()
            .filter(|b| b.keyframe)
            .map(|b| Keyframe { frame: b.frame, bbox: b.bbox, occluded: b.occluded, outside: b.outside, source: Source::Imported })
            .collect();
        // CVAT extends a track whose last keyframe is visible to the end of the task.
        if let Some(last) = keyframes.last().filter(|k| !k.outside && k.frame + 1 < seq.frame_count).cloned() {
            keyframes.push(Keyframe { frame: seq.frame_count - 1, ..last });
        }
        // An outside keyframe right after the last visible one only closes the track: drop it.
        if let [.., a, b] = keyframes.as_slice() {
            if b.outside && !a.outside && b.frame == a.frame + 1 {
                keyframes.pop();
            }
        }
        // Leading outside keyframes carry nothing.
        while keyframes.first().is_some_and(|k| k.outside) {
            keyframes.remove(0);
        }
        if !keyframes.is_empty() {
            parts.entry((id, t.label)).or_default().push((Track { keyframes }, t.at));
        }
    }
    for ((id, target), mut list) in parts {
        list.sort_by_key(|(t, _)| t.span().map(|s| s.0));
        let mut merged = Track::default();
        let mut last_at = 0;
        for (part, at) in list {
            let first = part.span().map_or(0, |s| s.0);
            if merged.keyframes.last().is_some_and(|k| k.frame >= first) {
                return Err(FormatError::at(
                    p.path,
                    p.line(at),
                    None,
                    format!("P{id} {target}: this track overlaps the one on line {} (one box per person and target per frame)", p.line(last_at)),
                ));
            }
            merged.append(part);
            last_at = at;
        }
        *seq.person_entry(id).track_slot(target) = Some(merged);
    }
    Ok(())
}

fn assemble_images(p: &Parser, seq: &mut Sequence, boxes: Vec<RawBox>) -> Result<(), FormatError> {
    // A box's track: (person_id or group_id or track_id, label); boxes with none of them stand alone.
    let explicit: Vec<Option<u32>> = boxes.iter().map(|b| b.person_id.or(b.group_id)).collect();
    let by_track: Vec<Option<u32>> = boxes.iter().map(|b| b.track_id).collect();
    let mut track_person: BTreeMap<u32, PersonId> = BTreeMap::new();
    let mut next = explicit.iter().flatten().max().map_or(1, |m| m + 1);
    let mut rows: BTreeMap<(PersonId, Target), Vec<RawBox>> = BTreeMap::new();
    for ((b, e), t) in boxes.into_iter().zip(explicit).zip(by_track) {
        let id = match (e, t) {
            (Some(id), _) => id,
            (None, Some(t)) => *track_person.entry(t).or_insert_with(|| {
                next += 1;
                next - 1
            }),
            (None, None) => {
                next += 1;
                next - 1
            }
        };
        rows.entry((id, b.label.expect("image boxes carry a label"))).or_default().push(b);
    }
    for ((id, target), mut list) in rows {
        list.sort_by_key(|b| b.frame);
        let mut keyframes = Vec::with_capacity(list.len());
        for (i, b) in list.iter().enumerate() {
            if i > 0 && list[i - 1].frame == b.frame {
                return Err(FormatError::at(
                    p.path,
                    p.line(b.at),
                    None,
                    format!("P{id} {target} has two boxes in frame {} (the other on line {})", b.frame, p.line(list[i - 1].at)),
                ));
            }
            keyframes.push(Keyframe { frame: b.frame, bbox: b.bbox, occluded: b.occluded, outside: false, source: Source::Imported });
            if list.get(i + 1).is_some_and(|n| n.frame > b.frame + 1) {
                keyframes.push(Keyframe::outside(b.frame + 1, b.bbox));
            }
        }
        let person: &mut Person = seq.person_entry(id);
        *person.track_slot(target) = Some(Track { keyframes });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{Spec, dataset};

    fn video_xml(spec: &Spec) -> (Sequence, Vec<u8>) {
        let seq = dataset(spec).sequences.remove(0);
        let mut out = Vec::new();
        super::super::cvat_write::video_to(&seq, &mut |s| {
            out.extend_from_slice(s.as_bytes());
            Ok(())
        })
        .unwrap();
        (seq, out)
    }

    fn both_ways(text: &[u8]) -> (Option<Result<Parsed, FormatError>>, Result<Parsed, FormatError>) {
        let p = Parser { text, path: Path::new("t.xml") };
        let parallel = parse_parallel(&p, 0).map(|st| finish(&p, st));
        let mut st = Scan::start();
        let sequential = scan(&p, &mut st, 0, text.len(), true).and_then(|()| finish(&p, st));
        (parallel, sequential)
    }

    #[test]
    fn two_halves_read_what_one_pass_reads() {
        let (_, xml) = video_xml(&Spec { frames: 300, persons: 6, ..Spec::default() });
        let (parallel, sequential) = both_ways(&xml);
        let parallel = parallel.expect("a plain export splits").unwrap();
        let sequential = sequential.unwrap();
        assert_eq!(parallel.sequence, sequential.sequence);
        assert!(!parallel.sequence.persons.is_empty());
    }

    #[test]
    fn a_fault_in_either_half_falls_back_to_the_sequential_message() {
        let (_, xml) = video_xml(&Spec { frames: 300, persons: 6, ..Spec::default() });
        let text = String::from_utf8(xml).unwrap();
        let n = text.len();
        // A broken box in the first half, one in the second half, and a mis-nested end tag late.
        let early = text.find("<box frame=").unwrap();
        let late = text[..n - 200].rfind("<box frame=").unwrap();
        for (at, from, to) in [(early, "<box frame=", "<box frame=\"x\" f="), (late, "<box frame=", "<box frame=\"-1\" f="), (late, "<box", "</image><box")] {
            let mut bad = text.clone();
            bad.replace_range(at..at + from.len(), to);
            let (parallel, sequential) = both_ways(bad.as_bytes());
            assert!(parallel.is_none(), "a faulty file must not be read in halves");
            assert!(sequential.is_err());
        }
        // A job's settings between tracks change how the boxes after it read: one pass only.
        let between = text[n / 2..].find("<track ").unwrap() + n / 2;
        let job = format!("{}<job><size>5</size></job>{}", &text[..between], &text[between..]);
        assert!(both_ways(job.as_bytes()).0.is_none());
        let late_job = format!("{}<job><start_frame>3</start_frame></job>{}", &text[..late], &text[late..]);
        assert!(both_ways(late_job.as_bytes()).0.is_none());
        // Element names that are not text: quick-xml's own comparison, in one pass.
        let mut odd = text.clone().into_bytes();
        odd.splice(late..late, b"<\xC0></\xC1>".iter().copied());
        assert!(both_ways(&odd).0.is_none());
        // Comments in the body make the split unsafe: read in one pass.
        let commented = text.replacen("<track ", "<!-- x --><track ", 2);
        assert!(both_ways(commented.as_bytes()).0.is_none());
    }

    #[test]
    fn a_truncated_file_is_refused_either_way() {
        let (_, xml) = video_xml(&Spec { frames: 200, persons: 4, ..Spec::default() });
        // Cut after the last box: both end tags are missing.
        let end = String::from_utf8_lossy(&xml).rfind("</box>").unwrap() + "</box>".len();
        let cut = &xml[..end];
        let (parallel, sequential) = both_ways(cut);
        let message = sequential.unwrap_err().to_string();
        assert_eq!(parallel.expect("well-formed halves").unwrap_err().to_string(), message);
        assert!(message.contains("file ends inside <track>: truncated?"), "{message}");
    }
}
