//! Reading CVAT for video and CVAT for images XML (1.1, and 1.0 whose boxes read the same) as
//! CVAT writes them for a task, a job or a project, following CVAT's own import rules: only
//! keyframes are kept (the rest re-interpolated), frame numbers are absolute
//! (`start_frame + i * step`), frames increase within a track.
//!
//! What Footing does not model is read past, not refused: polygons, polylines, points,
//! skeletons (with their nested shapes), masks, cuboids, ellipses and tags are counted per kind
//! for the import note; attributes other than `person_id` and `track_id` are ignored; a rotated
//! box becomes its axis-aligned bounds. Labels map to body/face through a [`LabelMap`].

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use std::borrow::Cow;

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::model::{BBox, Keyframe, Person, PersonId, Sequence, Source, Target, Track};

use super::labels::{LabelCounts, LabelMap, ShapeKind, UnmappedLabels};
use super::{FormatError, error::line_col};

/// One task (or the job) of the file: the frame numbering of its boxes and its size.
#[derive(Clone, Debug, PartialEq)]
struct TaskMeta {
    id: Option<u32>,
    name: Option<String>,
    size: Option<u32>,
    start_frame: u32,
    step: u32,
    width: Option<u32>,
    height: Option<u32>,
    subset: Option<String>,
    /// Where the task's frames start in a project export's numbering (see `Meta::number_tasks`).
    offset: u32,
}

impl Default for TaskMeta {
    fn default() -> Self {
        TaskMeta { id: None, name: None, size: None, start_frame: 0, step: 1, width: None, height: None, subset: None, offset: 0 }
    }
}

#[derive(Clone, Default, PartialEq)]
struct Meta {
    version: Option<(String, usize)>,
    project: Option<String>,
    /// Tasks in file order; a task or job export has one, a project export one per task.
    tasks: Vec<TaskMeta>,
    /// `<original_size>` directly under `<meta>` (job exports).
    width: Option<u32>,
    height: Option<u32>,
}

impl Meta {
    fn task(&self, i: usize) -> TaskMeta {
        self.tasks.get(i).cloned().unwrap_or_default()
    }

    /// A project export numbers frames across its tasks (CVAT's `abs_frame_id`): task frames
    /// follow each other in (subset, task id) order, each subset counting from 0.
    fn number_tasks(&mut self) {
        if self.project.is_none() || self.tasks.len() < 2 {
            return;
        }
        let mut order: Vec<usize> = (0..self.tasks.len()).collect();
        order.sort_by(|&a, &b| (&self.tasks[a].subset, self.tasks[a].id).cmp(&(&self.tasks[b].subset, self.tasks[b].id)));
        let mut next: BTreeMap<Option<String>, u32> = BTreeMap::new();
        for i in order {
            let t = &mut self.tasks[i];
            let at = next.entry(t.subset.clone()).or_default();
            t.offset = *at;
            *at = at.saturating_add(t.size.unwrap_or(0));
        }
    }

    /// The task a `task_id` attribute names (the first task when there is none or one task).
    fn task_index(&self, task_id: Option<u32>) -> Option<usize> {
        match task_id {
            Some(id) if self.tasks.len() > 1 => self.tasks.iter().position(|t| t.id == Some(id)),
            _ => Some(0),
        }
    }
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
    /// Image boxes only (a track's boxes carry its label).
    label: Option<Box<str>>,
    /// A track box's task; an image box's image group (`Scan::image_groups`).
    task: usize,
    /// Byte offset of the element (lines are counted only for error messages).
    at: usize,
}

#[derive(Clone)]
struct RawTrack {
    label: String,
    group_id: Option<u32>,
    task: usize,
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
                Cow::Borrowed(b) if !b.contains(&b'&') => {
                    Cow::Borrowed(std::str::from_utf8(b).map_err(|_| self.err(offset, format!("value of '{key}' is not UTF-8")))?)
                }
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

/// A parsed CVAT file: one sequence per task (a project export may hold several).
#[derive(Debug)]
pub struct Parsed {
    pub sequences: Vec<Sequence>,
    pub mode_images: bool,
    /// The project's name in a project export.
    pub project: Option<String>,
    /// What was read past or changed on the way in, for the import note.
    pub notes: Vec<String>,
    /// Every label with its shapes per kind (boxes included).
    pub counts: LabelCounts,
    /// Boxes the file holds of labels mapped to skip.
    pub skipped_boxes: usize,
}

pub fn parse(text: &[u8], path: &Path, labels: &LabelMap) -> Result<Parsed, FormatError> {
    let p = Parser { text, path };
    if let Some(st) = parse_parallel(&p, PARALLEL_MIN_BYTES) {
        return finish(&p, st, labels);
    }
    let mut st = Scan::start();
    scan(&p, &mut st, 0, text.len(), true)?;
    finish(&p, st, labels)
}

/// The attribute a `<box>` is reading: one Footing knows, or one it reads past.
#[derive(Clone, Copy, PartialEq)]
enum BoxAttr {
    PersonId,
    TrackId,
    Other,
}

/// Everything the scanner carries from one event to the next.
#[derive(Clone, Default)]
struct Scan {
    meta: Meta,
    stack: Vec<Cow<'static, str>>,
    tracks: Vec<RawTrack>,
    image_boxes: Vec<RawBox>,
    /// The open `<image>`: its frame, image group and offset.
    image_frame: Option<(u32, usize, usize)>,
    images_seen: usize,
    /// CVAT for images: the images of each (task, subset), in file order.
    image_groups: Vec<ImageGroup>,
    current_box: Option<RawBox>,
    current_attr: Option<(BoxAttr, usize)>,
    /// Inside a shape Footing reads past: the stack depth of that element.
    skip_at: Option<usize>,
    /// Shapes other than boxes, per label and kind.
    other_shapes: LabelCounts,
    rotated: usize,
    saw_root: bool,
}

impl Scan {
    fn start() -> Self {
        Scan::default()
    }

    /// Between two top-level elements: nothing half-read.
    fn at_top_level(&self) -> bool {
        self.stack.len() == 1 && self.current_box.is_none() && self.current_attr.is_none() && self.image_frame.is_none() && self.skip_at.is_none()
    }
}

/// The images of one (task, subset) of a CVAT-for-images file: its frames are the `<image>`
/// elements as listed (an id listed twice is one image, as Datumaro merges it). The task's
/// `<size>` is not a limit: Datumaro writes tasks smaller than the images under them.
#[derive(Clone, Debug, Default)]
struct ImageGroup {
    task: usize,
    subset: Option<String>,
    /// Image id → frame (its place in the listing).
    frames: std::collections::HashMap<u32, u32>,
    /// The largest image size listed.
    size: Option<(u32, u32)>,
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
    // boxes read: only one pass sees them in order. Images, too, are numbered in file order.
    if !a.at_top_level() || a.meta != header_meta || b.meta != header_meta || a.images_seen + b.images_seen > 0 {
        return None;
    }
    a.tracks.append(&mut b.tracks);
    a.other_shapes.merge(&b.other_shapes);
    a.rotated += b.rotated;
    a.stack = b.stack;
    a.current_box = b.current_box;
    a.current_attr = b.current_attr;
    a.image_frame = b.image_frame;
    a.skip_at = b.skip_at;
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
                if st.skip_at.is_some() {
                    // Inside a shape Footing reads past (a skeleton's points, a mask's children).
                    if !is_empty {
                        st.stack.push(name);
                    }
                    continue;
                }
                let parent = st.stack.last().map(|c| c.as_ref());
                let mut skipped = false;
                match (parent, name.as_ref()) {
                    (None, "annotations") => st.saw_root = true,
                    (None, other) => return Err(p.err(offset, format!("root element is <{other}>, expected <annotations>"))),
                    (Some("meta" | "tasks"), "task" | "job") => st.meta.tasks.push(TaskMeta::default()),
                    (Some("meta"), "project") => st.meta.project = Some(String::new()),
                    (Some("annotations"), "track") => {
                        let a = p.attrs(e, offset)?;
                        // No label reads as the empty one, as Datumaro reads it: mapped like any other.
                        let label = get(&a, "label").unwrap_or_default().to_string();
                        let group_id = opt_u32(p, &a, "group_id", offset)?.filter(|g| *g != 0);
                        let task = task_of(p, st, &a, offset)?;
                        st.tracks.push(RawTrack { label, group_id, task, at: offset, boxes: Vec::new() });
                    }
                    (Some("annotations"), "image") => {
                        let a = p.attrs(e, offset)?;
                        let id = req_u32(p, &a, "id", offset)?;
                        let subset = get(&a, "subset").map(str::to_string);
                        let task = image_task(p, st, &a, subset.as_deref(), offset)?;
                        let subset = subset.or_else(|| st.meta.task(task).subset.clone());
                        let g = match st.image_groups.iter().position(|g| g.task == task && g.subset == subset) {
                            Some(g) => g,
                            None => {
                                st.image_groups.push(ImageGroup { task, subset, ..ImageGroup::default() });
                                st.image_groups.len() - 1
                            }
                        };
                        let size = match (opt_u32(p, &a, "width", offset)?, opt_u32(p, &a, "height", offset)?) {
                            (Some(w), Some(h)) => Some((w, h)),
                            _ => None,
                        };
                        let group = &mut st.image_groups[g];
                        let next = group.frames.len() as u32;
                        let frame = *group.frames.entry(id).or_insert(next);
                        if let Some((w, h)) = size {
                            let at = group.size.get_or_insert((w, h));
                            *at = (at.0.max(w), at.1.max(h));
                        }
                        st.images_seen += 1;
                        st.image_frame = Some((frame, g, offset));
                    }
                    (Some("track"), "box") => {
                        let a = p.attrs(e, offset)?;
                        let track = st.tracks.last().ok_or_else(|| p.err(offset, "<box> outside a <track> or <image>"))?;
                        let task = track.task;
                        let abs = req_u32(p, &a, "frame", offset)?;
                        let frame = relative(&st.meta.task(task), p, abs, offset)?;
                        let keyframe = flag(p, &a, "keyframe", offset)?.ok_or_else(|| p.err(offset, "<box> in a track needs keyframe=\"0|1\""))?;
                        st.current_box = Some(RawBox {
                            frame,
                            keyframe,
                            outside: flag(p, &a, "outside", offset)?.unwrap_or(false),
                            occluded: flag(p, &a, "occluded", offset)?.unwrap_or(false),
                            bbox: corners(p, &a, offset, &mut st.rotated)?,
                            person_id: None,
                            track_id: None,
                            group_id: None,
                            label: None,
                            task,
                            at: offset,
                        });
                    }
                    (Some("image"), "box") => {
                        let a = p.attrs(e, offset)?;
                        let Some((frame, group, _)) = st.image_frame else {
                            return Err(p.err(offset, "<box> inside an <image> that is not directly under <annotations>"));
                        };
                        let label = get(&a, "label").unwrap_or_default();
                        st.current_box = Some(RawBox {
                            frame,
                            keyframe: true,
                            outside: false,
                            occluded: flag(p, &a, "occluded", offset)?.unwrap_or(false),
                            bbox: corners(p, &a, offset, &mut st.rotated)?,
                            person_id: None,
                            track_id: None,
                            group_id: opt_u32(p, &a, "group_id", offset)?.filter(|g| *g != 0),
                            label: Some(label.into()),
                            task: group,
                            at: offset,
                        });
                    }
                    (Some(parent @ ("track" | "image" | "annotations")), other) if ShapeKind::from_element(other).is_some() && other != "box" => {
                        let kind = ShapeKind::from_element(other).expect("checked");
                        let label = if parent == "track" {
                            st.tracks.last().map(|t| t.label.clone())
                        } else {
                            p.attrs(e, offset)?.iter().find(|(k, _)| *k == "label").map(|(_, v)| v.to_string())
                        };
                        // A shape of another kind directly under <annotations> is only a tag (video tags).
                        if parent != "annotations" || kind == ShapeKind::Tag {
                            st.other_shapes.add(label.as_deref().unwrap_or_default(), kind, 1);
                        }
                        skipped = true;
                    }
                    (Some("box"), "attribute") => {
                        let a = p.attrs(e, offset)?;
                        let n = get(&a, "name").ok_or_else(|| p.err(offset, "<attribute> without name"))?;
                        let which = match n {
                            "person_id" => BoxAttr::PersonId,
                            "track_id" => BoxAttr::TrackId,
                            _ => BoxAttr::Other,
                        };
                        st.current_attr = Some((which, offset));
                    }
                    _ => {}
                }
                if is_empty {
                    close(p, &name, st, offset)?;
                    if name == "attribute"
                        && let Some((which, at)) = st.current_attr.take().filter(|(w, _)| *w != BoxAttr::Other)
                    {
                        return Err(p.err(at, format!("attribute '{}' has no value", attr_name(which))));
                    }
                } else {
                    st.stack.push(name);
                    if skipped {
                        st.skip_at = Some(st.stack.len());
                    }
                }
            }
            Event::Text(t) => {
                if st.skip_at.is_some() {
                    continue;
                }
                let value = t.unescape().map_err(|e| p.err(offset, format!("bad text: {e}")))?;
                let n = st.stack.len();
                let up = |i: usize| n.checked_sub(i).map_or("", |j| st.stack[j].as_ref());
                let task = st.meta.tasks.last_mut();
                match (up(3), up(2), up(1), task) {
                    (_, "annotations", "version", _) => st.meta.version = Some((value.trim().to_string(), offset)),
                    (_, "meta", "project", _) => {}
                    (_, "project", "name", _) => st.meta.project = Some(value.into_owned()),
                    (_, "task" | "job", "id", Some(t)) => t.id = Some(num(p, "id", &value, offset)?),
                    (_, "task" | "job", "name", Some(t)) => t.name = Some(value.into_owned()),
                    (_, "task" | "job", "size", Some(t)) => t.size = Some(num(p, "size", &value, offset)?),
                    (_, "task" | "job", "start_frame", Some(t)) => t.start_frame = num(p, "start_frame", &value, offset)?,
                    (_, "task" | "job", "frame_filter", Some(t)) => t.step = parse_step(p, &value, offset)?,
                    (_, "task" | "job", "subset", Some(t)) => t.subset = Some(value.into_owned()),
                    ("task" | "job", "original_size", "width", Some(t)) => t.width = Some(num(p, "width", &value, offset)?),
                    ("task" | "job", "original_size", "height", Some(t)) => t.height = Some(num(p, "height", &value, offset)?),
                    (_, "original_size", "width", _) => st.meta.width = Some(num(p, "width", &value, offset)?),
                    (_, "original_size", "height", _) => st.meta.height = Some(num(p, "height", &value, offset)?),
                    (_, "box", "attribute", _) => {
                        // Text split in two (a comment or CDATA inside) or an attribute of a box
                        // that did not open inside a track or image: both are malformed.
                        let (Some((which, at)), Some(b)) = (st.current_attr.take(), st.current_box.as_mut()) else {
                            return Err(p.err(offset, "unexpected text: an <attribute> value must be inside a <box> of a <track> or <image>"));
                        };
                        match which {
                            BoxAttr::PersonId => b.person_id = Some(num(p, "person_id", &value, at)?),
                            BoxAttr::TrackId => b.track_id = Some(num(p, "track_id", &value, at)?),
                            // Read past, but only once: a second text in one attribute is malformed.
                            BoxAttr::Other => st.current_attr = None,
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
                if let Some(depth) = st.skip_at {
                    if st.stack.len() >= depth {
                        continue;
                    }
                    st.skip_at = None;
                    continue;
                }
                if name == "attribute"
                    && let Some((which, at)) = st.current_attr.take().filter(|(w, _)| *w != BoxAttr::Other)
                {
                    return Err(p.err(at, format!("attribute '{}' has no value", attr_name(which))));
                }
                if name == "meta" {
                    st.meta.number_tasks();
                }
                close(p, &name, st, offset)?;
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(())
}

fn attr_name(a: BoxAttr) -> &'static str {
    match a {
        BoxAttr::PersonId => "person_id",
        BoxAttr::TrackId => "track_id",
        BoxAttr::Other => "?",
    }
}

/// The task of an `<image>`: the one its `task_id` names, else in a project export the one task
/// of its `subset` (Datumaro's project files tie images to tasks only by subset), else the first.
fn image_task(p: &Parser, st: &Scan, a: &Attrs<'_>, subset: Option<&str>, offset: usize) -> Result<usize, FormatError> {
    if a.iter().any(|(k, _)| *k == "task_id") || st.meta.tasks.len() < 2 {
        return task_of(p, st, a, offset);
    }
    let mut of_subset = st.meta.tasks.iter().enumerate().filter(|(_, t)| subset.is_some() && t.subset.as_deref() == subset);
    Ok(match (of_subset.next(), of_subset.next()) {
        (Some((i, _)), None) => i,
        _ => 0,
    })
}

/// The task index of a track or image: its `task_id` attribute in a project export.
fn task_of(p: &Parser, st: &Scan, a: &Attrs<'_>, offset: usize) -> Result<usize, FormatError> {
    let id = opt_u32(p, a, "task_id", offset)?;
    st.meta.task_index(id).ok_or_else(|| p.err(offset, format!("task_id {} is not a task of this project's <meta>", id.unwrap_or(0))))
}

/// A scan that checks end names itself compares text, so it takes only names that are text (any
/// error sends the file back to one pass, which reports quick-xml's own message).
fn utf8_name(p: &Parser, name: &[u8], offset: usize) -> Result<(), FormatError> {
    std::str::from_utf8(name).map(|_| ()).map_err(|_| p.err(offset, "element name is not UTF-8"))
}

/// After the last event: the checks on the whole file, then one sequence per task.
fn finish(p: &Parser, st: Scan, labels: &LabelMap) -> Result<Parsed, FormatError> {
    if !st.saw_root {
        return Err(FormatError::file(p.path, "no <annotations> element: not a CVAT XML file"));
    }
    if let Some(open) = st.stack.last() {
        return Err(p.err(p.text.len(), format!("file ends inside <{open}>: truncated?")));
    }
    let mut notes = Vec::new();
    // No version (hand-written files) reads as 1.1.
    if let Some((v, at)) = &st.meta.version {
        match v.as_str() {
            "1.1" => {}
            "1.0" => {
                notes.push(format!("{}: CVAT XML 1.0 (the 2018 format): boxes and tracks read as in 1.1; its attribute syntax is not read", p.path.display()))
            }
            _ => return Err(p.err(*at, format!("CVAT XML version {v} is not known (Footing reads 1.1 and 1.0)"))),
        }
    }
    // Every label with what it holds; the unmapped ones stop the import here, all named at once.
    let mut counts = st.other_shapes.clone();
    for t in &st.tracks {
        counts.add(&t.label, ShapeKind::Box, t.boxes.len());
    }
    for b in &st.image_boxes {
        counts.add(b.label.as_deref().unwrap_or_default(), ShapeKind::Box, 1);
    }
    let unmapped = counts.unmapped(labels);
    if !unmapped.is_empty() {
        let refusal = UnmappedLabels(unmapped);
        return Err(FormatError { unmapped: Some(Box::new(refusal.clone())), ..FormatError::file(p.path, refusal.to_string()) });
    }
    let target_of = |label: &str| labels.resolve(label).and_then(|c| c.target());
    let mode_images = st.tracks.is_empty() && st.images_seen > 0;
    let skipped_boxes = st.tracks.iter().filter(|t| target_of(&t.label).is_none()).map(|t| t.boxes.len()).sum::<usize>()
        + st.image_boxes.iter().filter(|b| target_of(b.label.as_deref().unwrap_or_default()).is_none()).count();
    let other: Vec<String> = {
        let mut per_kind: BTreeMap<ShapeKind, usize> = BTreeMap::new();
        for kinds in st.other_shapes.0.values() {
            for (k, n) in kinds {
                *per_kind.entry(*k).or_default() += n;
            }
        }
        per_kind.iter().map(|(k, n)| format!("{n} {}", k.name())).collect()
    };
    if !other.is_empty() {
        notes.push(format!("{}: read past what Footing does not model: {}", p.path.display(), other.join(", ")));
    }
    if skipped_boxes > 0 {
        let names: BTreeSet<&str> = st
            .tracks
            .iter()
            .map(|t| t.label.as_str())
            .chain(st.image_boxes.iter().map(|b| b.label.as_deref().unwrap_or_default()))
            .filter(|l| target_of(l).is_none())
            .collect();
        notes.push(format!(
            "{}: left out {skipped_boxes} boxes of labels mapped to skip ({})",
            p.path.display(),
            names.into_iter().collect::<Vec<_>>().join(", ")
        ));
    }
    if st.rotated > 0 {
        notes.push(format!("{}: {} rotated boxes imported as their axis-aligned bounds", p.path.display(), st.rotated));
    }
    let mut sequences = Vec::new();
    let mut names_seen: BTreeSet<String> = BTreeSet::new();
    let base_name = |task: &TaskMeta| {
        task.name
            .clone()
            .filter(|n| !n.trim().is_empty())
            .unwrap_or_else(|| p.path.file_stem().map_or_else(|| "sequence".into(), |s| s.to_string_lossy().into_owned()))
    };
    let mut unique = |name: String, task: &TaskMeta, i: usize| {
        if names_seen.insert(name.clone()) {
            return name;
        }
        let name = format!("{name} (task {})", task.id.map_or_else(|| (i + 1).to_string(), |id| id.to_string()));
        names_seen.insert(name.clone());
        name
    };
    let check_frames = |task: &TaskMeta, frame_count: u32| match crate::limits::frames_error(u64::from(frame_count)) {
        Some(e) => Err(FormatError::file(p.path, format!("task {}: {e}", task.name.as_deref().unwrap_or("?")))),
        None => Ok(()),
    };
    if mode_images {
        // One sequence per (task, subset), tasks in file order and a task's subsets as listed.
        let groups = st.image_groups;
        let mut boxes: Vec<Vec<RawBox>> = vec![Vec::new(); groups.len()];
        for b in st.image_boxes.into_iter().filter(|b| target_of(b.label.as_deref().unwrap_or_default()).is_some()) {
            boxes[b.task].push(b);
        }
        let mut order: Vec<usize> = (0..groups.len()).collect();
        order.sort_by_key(|&g| groups[g].task);
        for g in order {
            let group = &groups[g];
            let task = st.meta.task(group.task);
            let frame_count = group.frames.len() as u32;
            check_frames(&task, frame_count)?;
            let (width, height) = frame_size(task.width.or(st.meta.width), task.height.or(st.meta.height), group.size, boxes[g].iter());
            let mut name = base_name(&task);
            let split = groups.iter().filter(|o| o.task == group.task).count() > 1;
            if let (true, Some(subset)) = (split, &group.subset) {
                name = format!("{name} ({subset})");
            }
            let mut seq = Sequence::new(unique(name, &task, group.task), width, height, frame_count, 25.0);
            assemble_images(p, &mut seq, std::mem::take(&mut boxes[g]), &target_of, &mut notes)?;
            sequences.push(seq);
        }
    } else {
        let task_count = st.meta.tasks.len().max(1);
        let mut tracks: Vec<Vec<RawTrack>> = vec![Vec::new(); task_count];
        for t in st.tracks.into_iter().filter(|t| target_of(&t.label).is_some()) {
            tracks[t.task].push(t);
        }
        for (i, task_tracks) in tracks.into_iter().enumerate() {
            let task = st.meta.task(i);
            let max_frame = task_tracks.iter().flat_map(|t| t.boxes.iter()).map(|b| b.frame + 1).max().unwrap_or(0);
            let frame_count = task.size.unwrap_or(max_frame).max(max_frame);
            check_frames(&task, frame_count)?;
            let (width, height) =
                frame_size(task.width.or(st.meta.width), task.height.or(st.meta.height), None, task_tracks.iter().flat_map(|t| t.boxes.iter()));
            let mut seq = Sequence::new(unique(base_name(&task), &task, i), width, height, frame_count, 25.0);
            assemble_tracks(p, &mut seq, task_tracks, &target_of, &mut notes)?;
            sequences.push(seq);
        }
    }
    Ok(Parsed { sequences, mode_images, project: st.meta.project.filter(|n| !n.is_empty()), notes, counts, skipped_boxes })
}

/// A sequence's frame size: `<original_size>`, else the largest image listed, else what holds
/// every box.
fn frame_size<'b>(width: Option<u32>, height: Option<u32>, images: Option<(u32, u32)>, boxes: impl Iterator<Item = &'b RawBox> + Clone) -> (u32, u32) {
    match (width, height, images) {
        (Some(w), Some(h), _) => (w, h),
        (_, _, Some(wh)) => wh,
        _ => {
            let w = boxes.clone().map(|b| b.bbox.right()).fold(1.0f64, f64::max).ceil() as u32;
            let h = boxes.map(|b| b.bbox.bottom()).fold(1.0f64, f64::max).ceil() as u32;
            (w, h)
        }
    }
}

fn close(p: &Parser, name: &str, st: &mut Scan, offset: usize) -> Result<(), FormatError> {
    match name {
        "box" => {
            let Some(b) = st.current_box.take() else {
                return Err(p.err(offset, "<box> outside a <track> or <image>"));
            };
            match (st.tracks.last_mut(), &b.label) {
                (_, Some(_)) => st.image_boxes.push(b),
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
        "image" => st.image_frame = None,
        _ => {}
    }
    Ok(())
}

/// CVAT's rel_frame_id: absolute frame number to 0-based index in the task.
fn relative(task: &TaskMeta, p: &Parser, abs: u32, offset: usize) -> Result<u32, FormatError> {
    let unknown = || {
        p.err(
            offset,
            format!(
                "unknown frame {abs} (task frames are {}start_frame {} + i·{}, i < {})",
                if task.offset > 0 { format!("{} + ", task.offset) } else { String::new() },
                task.start_frame,
                task.step,
                task.size.map_or("?".into(), |s| s.to_string())
            ),
        )
    };
    let d = abs.checked_sub(task.offset).and_then(|a| a.checked_sub(task.start_frame)).ok_or_else(unknown)?;
    if d % task.step != 0 {
        return Err(unknown());
    }
    let rel = d / task.step;
    if task.size.is_some_and(|s| rel >= s) {
        return Err(unknown());
    }
    Ok(rel)
}

fn parse_step(p: &Parser, value: &str, offset: usize) -> Result<u32, FormatError> {
    let v = value.trim();
    if v.is_empty() {
        return Ok(1);
    }
    let rest = v.strip_prefix("step").map(str::trim_start).and_then(|r| r.strip_prefix('='));
    rest.and_then(|r| r.trim().parse::<u32>().ok()).filter(|s| *s >= 1).ok_or_else(|| p.err(offset, format!("frame_filter '{v}' is not 'step=N' with N ≥ 1")))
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

/// `0`/`1` as CVAT writes flags; `true`/`false` (any case) as some converters do.
fn flag(p: &Parser, a: &Attrs<'_>, key: &str, offset: usize) -> Result<Option<bool>, FormatError> {
    match get(a, key) {
        None => Ok(None),
        Some("0") => Ok(Some(false)),
        Some("1") => Ok(Some(true)),
        Some(v) if v.eq_ignore_ascii_case("false") => Ok(Some(false)),
        Some(v) if v.eq_ignore_ascii_case("true") => Ok(Some(true)),
        Some(v) => Err(p.err(offset, format!("{key}=\"{v}\": expected 0 or 1"))),
    }
}

/// The box's corners; a rotated box (CVAT: degrees clockwise about its centre) becomes the
/// axis-aligned bounds of its four corners.
fn corners(p: &Parser, a: &Attrs<'_>, offset: usize, rotated: &mut usize) -> Result<BBox, FormatError> {
    let mut c = [0.0f64; 4];
    for (slot, key) in c.iter_mut().zip(["xtl", "ytl", "xbr", "ybr"]) {
        let v = get(a, key).ok_or_else(|| p.err(offset, format!("<box> without '{key}'")))?;
        *slot = num::<f64>(p, key, v, offset)?;
        if !slot.is_finite() {
            return Err(p.err(offset, format!("{key}=\"{v}\" is not finite")));
        }
    }
    let b = BBox::new(c[0], c[1], c[2] - c[0], c[3] - c[1]);
    if !b.is_valid() {
        return Err(p.err(offset, format!("box with xbr ≤ xtl or ybr ≤ ytl ({} {} {} {})", c[0], c[1], c[2], c[3])));
    }
    if let Some(v) = get(a, "rotation") {
        let deg: f64 = num(p, "rotation", v, offset)?;
        if !deg.is_finite() {
            return Err(p.err(offset, format!("rotation=\"{v}\" is not finite")));
        }
        if deg.rem_euclid(360.0) != 0.0 {
            *rotated += 1;
            return Ok(rotated_bounds(&b, deg));
        }
    }
    Ok(b)
}

/// Axis-aligned bounds of `b` turned by `deg` degrees about its centre.
fn rotated_bounds(b: &BBox, deg: f64) -> BBox {
    let (s, c) = deg.to_radians().sin_cos();
    let (hw, hh) = (b.w / 2.0, b.h / 2.0);
    let (ew, eh) = (hw * c.abs() + hh * s.abs(), hw * s.abs() + hh * c.abs());
    let (cx, cy) = (b.x + hw, b.y + hh);
    BBox::new(cx - ew, cy - eh, 2.0 * ew, 2.0 * eh)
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

/// Frames where a track shows a box (from its first to its last non-outside box).
fn present_span(t: &RawTrack) -> Option<(u32, u32)> {
    let first = t.boxes.iter().find(|b| !b.outside)?.frame;
    let last = t.boxes.iter().rev().find(|b| !b.outside)?.frame;
    Some((first, last))
}

fn assemble_tracks(
    p: &Parser,
    seq: &mut Sequence,
    tracks: Vec<RawTrack>,
    target_of: &dyn Fn(&str) -> Option<Target>,
    notes: &mut Vec<String>,
) -> Result<(), FormatError> {
    let mut explicit = Vec::with_capacity(tracks.len());
    let mut from_group = Vec::with_capacity(tracks.len());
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
        from_group.push(id.is_none() && t.group_id.is_some());
        explicit.push(id.or(t.group_id));
    }
    // A group (CVAT's group_id) ties the parts of one object: a body box and a face box, or a
    // box and a skeleton. It is the person only while it holds one box per target per frame; a
    // group of two overlapping body tracks is two people, each then gets an id of its own.
    let mut broken_groups = BTreeSet::new();
    {
        let mut spans: BTreeMap<(u32, Target), Vec<(u32, u32)>> = BTreeMap::new();
        for (i, t) in tracks.iter().enumerate() {
            if let (true, Some(g), Some(target), Some(span)) = (from_group[i], t.group_id, target_of(&t.label), present_span(t)) {
                let list = spans.entry((g, target)).or_default();
                if list.iter().any(|s| s.0 <= span.1 && span.0 <= s.1) {
                    broken_groups.insert(g);
                }
                list.push(span);
            }
        }
    }
    if !broken_groups.is_empty() {
        for (e, (t, g)) in explicit.iter_mut().zip(tracks.iter().zip(&from_group)) {
            if *g && t.group_id.is_some_and(|g| broken_groups.contains(&g)) {
                *e = None;
            }
        }
        notes.push(format!(
            "{}: group_id {} holds two boxes of one target on one frame: its tracks are imported as separate persons",
            p.path.display(),
            broken_groups.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
        ));
    }
    let ids = identities(&explicit);
    let mut kept_interpolated_boxes = 0;
    let kept_interpolated = &mut kept_interpolated_boxes;
    let mut parts: BTreeMap<(PersonId, Target), Vec<(Track, usize)>> = BTreeMap::new();
    for (t, id) in tracks.into_iter().zip(ids) {
        let Some(target) = target_of(&t.label) else { continue };
        // A track of polygons, points or a skeleton holds no box (its shapes were counted).
        if t.boxes.is_empty() {
            continue;
        }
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
        // CVAT's rule drops interpolated boxes; one that re-interpolation would not give back
        // (moved by a script or a hand, or flagged occluded on its own) stays, as a keyframe.
        let interpolated = Track { keyframes: keyframes.clone() };
        let mut kept = 0;
        for b in t.boxes.iter().filter(|b| !b.keyframe && !b.outside) {
            let differs = interpolated.box_at(b.frame).is_none_or(|fb| {
                fb.occluded != b.occluded
                    || [(fb.bbox.x, b.bbox.x), (fb.bbox.y, b.bbox.y), (fb.bbox.w, b.bbox.w), (fb.bbox.h, b.bbox.h)]
                        .iter()
                        .any(|(u, v)| (u - v).abs() > KEEP_INTERPOLATED_PX)
            });
            if differs {
                kept += 1;
                // (It may fall on the frame of the extension keyframe above, which it replaces.)
                keyframes.retain(|k| k.frame != b.frame);
                keyframes.push(Keyframe { frame: b.frame, bbox: b.bbox, occluded: b.occluded, outside: false, source: Source::Imported });
            }
        }
        if kept > 0 {
            keyframes.sort_by_key(|k| k.frame);
            *kept_interpolated += kept;
        }
        // Consecutive outside keyframes say the same as the first of them.
        keyframes.dedup_by(|b, a| a.outside && b.outside);
        // An outside keyframe right after the last visible one only closes the track: drop it.
        if let [.., a, b] = keyframes.as_slice()
            && b.outside
            && !a.outside
            && b.frame == a.frame + 1
        {
            keyframes.pop();
        }
        // Leading outside keyframes carry nothing.
        while keyframes.first().is_some_and(|k| k.outside) {
            keyframes.remove(0);
        }
        if !keyframes.is_empty() {
            parts.entry((id, target)).or_default().push((Track { keyframes }, t.at));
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
    if kept_interpolated_boxes > 0 {
        notes.push(format!(
            "{}: {kept_interpolated_boxes} interpolated boxes (keyframe=0) differ from the re-interpolation of their keyframes by more than {KEEP_INTERPOLATED_PX} px or in 'occluded': kept as keyframes",
            p.path.display()
        ));
    }
    Ok(())
}

/// CVAT writes coordinates with two decimals: below this, an interpolated box is CVAT's own.
const KEEP_INTERPOLATED_PX: f64 = 0.5;

fn assemble_images(
    p: &Parser,
    seq: &mut Sequence,
    boxes: Vec<RawBox>,
    target_of: &dyn Fn(&str) -> Option<Target>,
    notes: &mut Vec<String>,
) -> Result<(), FormatError> {
    // Images are independent: a box is a person of its own unless its `person_id` (the person
    // across images) or `track_id` attribute says otherwise, or its group ties it to the other
    // target's box on the same image (a body and its face). A group holding two boxes of one
    // target on an image is two people: its boxes stand alone.
    let target = |b: &RawBox| target_of(b.label.as_deref().unwrap_or_default()).expect("only mapped boxes reach here");
    let mut group_use: BTreeMap<(u32, u32, Target), usize> = BTreeMap::new();
    for b in boxes.iter().filter(|b| b.person_id.is_none() && b.track_id.is_none()) {
        if let Some(g) = b.group_id {
            *group_use.entry((b.frame, g, target(b))).or_default() += 1;
        }
    }
    let broken: BTreeSet<(u32, u32)> = group_use.iter().filter(|(_, n)| **n > 1).map(|((f, g, _), _)| (*f, *g)).collect();
    if !broken.is_empty() {
        notes.push(format!(
            "{}: {} groups hold two boxes of one target on one image: their boxes are imported as separate persons",
            p.path.display(),
            broken.len()
        ));
    }
    let mut next = boxes.iter().filter_map(|b| b.person_id).max().map_or(1, |m| m + 1);
    let mut fresh = || {
        next += 1;
        next - 1
    };
    let mut track_person: BTreeMap<u32, PersonId> = BTreeMap::new();
    let mut group_person: BTreeMap<(u32, u32), PersonId> = BTreeMap::new();
    let mut rows: BTreeMap<(PersonId, Target), Vec<RawBox>> = BTreeMap::new();
    for b in boxes {
        let id = match (b.person_id, b.track_id, b.group_id) {
            (Some(id), _, _) => id,
            (None, Some(t), _) => *track_person.entry(t).or_insert_with(&mut fresh),
            (None, None, Some(g)) if !broken.contains(&(b.frame, g)) => *group_person.entry((b.frame, g)).or_insert_with(&mut fresh),
            _ => fresh(),
        };
        rows.entry((id, target(&b))).or_default().push(b);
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
            if list.get(i + 1).is_some_and(|n| n.frame > b.frame + 1) || (i + 1 == list.len() && b.frame + 1 < seq.frame_count) {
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
        let parallel = parse_parallel(&p, 0).map(|st| finish(&p, st, &LabelMap::default()));
        let mut st = Scan::start();
        let sequential = scan(&p, &mut st, 0, text.len(), true).and_then(|()| finish(&p, st, &LabelMap::default()));
        (parallel, sequential)
    }

    #[test]
    fn two_halves_read_what_one_pass_reads() {
        let (_, xml) = video_xml(&Spec { frames: 300, persons: 6, ..Spec::default() });
        let (parallel, sequential) = both_ways(&xml);
        let parallel = parallel.expect("a plain export splits").unwrap();
        let sequential = sequential.unwrap();
        assert_eq!(parallel.sequences, sequential.sequences);
        assert!(!parallel.sequences[0].persons.is_empty());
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
