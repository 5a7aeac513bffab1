//! Writing CVAT for video 1.1 and CVAT for images 1.1 XML, in the element order current CVAT uses.

use std::fmt::Write as _;

use quick_xml::escape::escape;

use crate::model::{PersonId, Sequence, Target};

/// The labels every Footing dump declares, with their attributes.
fn labels_xml(out: &mut String, images: bool) {
    out.push_str("      <labels>\n");
    for (target, color) in [(Target::Body, "#3d9df3"), (Target::Face, "#f3a53d")] {
        let _ = write!(
            out,
            "        <label>\n          <name>{target}</name>\n          <color>{color}</color>\n          <type>rectangle</type>\n          <attributes>\n"
        );
        let mut attrs = vec!["person_id"];
        if images {
            attrs.push("track_id");
        }
        for a in attrs {
            let _ = write!(
                out,
                "            <attribute>\n              <name>{a}</name>\n              <mutable>False</mutable>\n              <input_type>number</input_type>\n              <default_value>0</default_value>\n              <values>0\n4294967295\n1</values>\n            </attribute>\n"
            );
        }
        out.push_str("          </attributes>\n        </label>\n");
    }
    out.push_str("      </labels>\n");
}

fn header(out: &mut String, seq: &Sequence, images: bool) {
    let name = escape(seq.name.as_str());
    let last = seq.frame_count.saturating_sub(1);
    let mode = if images { "annotation" } else { "interpolation" };
    let stamp = "1970-01-01 00:00:00.000000+00:00";
    let _ = write!(
        out,
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<annotations>\n  <version>1.1</version>\n  <meta>\n    <task>\n      <id>1</id>\n      <name>{name}</name>\n      <size>{}</size>\n      <mode>{mode}</mode>\n      <overlap>0</overlap>\n      <bugtracker></bugtracker>\n      <created>{stamp}</created>\n      <updated>{stamp}</updated>\n      <subset>default</subset>\n      <start_frame>0</start_frame>\n      <stop_frame>{last}</stop_frame>\n      <frame_filter></frame_filter>\n      <segments>\n        <segment>\n          <id>1</id>\n          <start>0</start>\n          <stop>{last}</stop>\n          <url></url>\n        </segment>\n      </segments>\n      <owner></owner>\n      <assignee></assignee>\n",
        seq.frame_count
    );
    labels_xml(out, images);
    if !images {
        let _ = write!(out, "      <original_size>\n        <width>{}</width>\n        <height>{}</height>\n      </original_size>\n", seq.width, seq.height);
    }
    let _ = write!(out, "    </task>\n    <dumped>{stamp}</dumped>\n  </meta>\n");
}

fn group_attr(id: PersonId) -> String {
    // CVAT reads group 0 as "no group".
    if id == 0 { String::new() } else { format!(" group_id=\"{id}\"") }
}

fn corners(out: &mut String, b: &crate::model::BBox) {
    let _ = write!(out, "xtl=\"{:.2}\" ytl=\"{:.2}\" xbr=\"{:.2}\" ybr=\"{:.2}\"", b.x, b.y, b.right(), b.bottom());
}

/// What a dump holds, for summaries and the outside checks.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct DumpCounts {
    pub tracks: usize,
    /// Boxes shown (outside boxes not counted).
    pub boxes: usize,
}

/// CVAT for video 1.1: every frame of a track, `keyframe="1"` on keyframes, and an `outside`
/// keyframe closing each visible run that ends before the sequence does.
/// Text is handed to `sink` in pieces of a few MB, so a long sequence streams to its file
/// instead of being built in memory first.
const CHUNK: usize = 4 << 20;

/// CVAT for video 1.1, streamed into `sink`.
pub fn video_to(seq: &Sequence, sink: &mut dyn FnMut(&str) -> std::io::Result<()>) -> std::io::Result<DumpCounts> {
    let mut out = String::with_capacity(CHUNK + (1 << 16));
    header(&mut out, seq, false);
    let mut counts = DumpCounts::default();
    let mut track_no = 0usize;
    for p in &seq.persons {
        for (target, track) in p.tracks() {
            let auto = track.keyframes.iter().any(|k| !k.source.is_manual());
            let source = if auto { "auto" } else { "manual" };
            let _ = writeln!(out, "  <track id=\"{track_no}\" label=\"{target}\" source=\"{source}\"{}>", group_attr(p.id));
            track_no += 1;
            counts.tracks += 1;
            let mut shown = track.boxes().peekable();
            for (i, k) in track.keyframes.iter().enumerate() {
                let next_key = track.keyframes.get(i + 1).map(|n| n.frame);
                if k.outside {
                    write_box(&mut out, p.id, k.frame, true, true, k.occluded, &k.bbox);
                    continue;
                }
                // The keyframe and the interpolated frames up to the next keyframe.
                while let Some(b) = shown.next_if(|b| next_key.is_none_or(|n| b.frame < n)) {
                    write_box(&mut out, p.id, b.frame, b.keyframe, false, b.occluded, &b.bbox);
                    counts.boxes += 1;
                    if out.len() >= CHUNK {
                        sink(&out)?;
                        out.clear();
                    }
                }
                let end = next_key.unwrap_or(k.frame + 1);
                if next_key.is_none() && end < seq.frame_count {
                    write_box(&mut out, p.id, end, true, true, k.occluded, &k.bbox);
                }
            }
            out.push_str("  </track>\n");
            if out.len() >= CHUNK {
                sink(&out)?;
                out.clear();
            }
        }
    }
    out.push_str("</annotations>\n");
    sink(&out)?;
    Ok(counts)
}

fn write_box(out: &mut String, person: PersonId, frame: u32, key: bool, outside: bool, occluded: bool, b: &crate::model::BBox) {
    let _ = write!(out, "    <box frame=\"{frame}\" keyframe=\"{}\" outside=\"{}\" occluded=\"{}\" ", u8::from(key), u8::from(outside), u8::from(occluded));
    corners(out, b);
    let _ = write!(out, " z_order=\"0\">\n      <attribute name=\"person_id\">{person}</attribute>\n    </box>\n");
}

/// CVAT for images 1.1: one `<image>` per frame (empty ones too), each visible box with its
/// `person_id`, a `track_id` (unique per track) and `group_id` = person id.
pub fn images(seq: &Sequence, image_name: impl Fn(u32) -> String) -> (String, DumpCounts) {
    let mut per_frame: Vec<Vec<(PersonId, usize, Target, crate::model::FrameBox)>> = vec![Vec::new(); seq.frame_count as usize];
    let mut counts = DumpCounts::default();
    let mut track_no = 0usize;
    for p in &seq.persons {
        for (target, track) in p.tracks() {
            for b in track.boxes() {
                if let Some(slot) = per_frame.get_mut(b.frame as usize) {
                    slot.push((p.id, track_no, target, b));
                    counts.boxes += 1;
                }
            }
            track_no += 1;
            counts.tracks += 1;
        }
    }
    let mut out = String::with_capacity(1024 + counts.boxes * 260);
    header(&mut out, seq, true);
    for (frame, boxes) in per_frame.iter().enumerate() {
        let _ =
            writeln!(out, "  <image id=\"{frame}\" name=\"{}\" width=\"{}\" height=\"{}\">", escape(image_name(frame as u32).as_str()), seq.width, seq.height);
        for (person, track, target, b) in boxes {
            let _ = write!(out, "    <box label=\"{target}\" source=\"manual\" occluded=\"{}\" ", u8::from(b.occluded));
            corners(&mut out, &b.bbox);
            let _ = write!(
                out,
                " z_order=\"0\"{}>\n      <attribute name=\"person_id\">{person}</attribute>\n      <attribute name=\"track_id\">{track}</attribute>\n    </box>\n",
                group_attr(*person)
            );
        }
        out.push_str("  </image>\n");
    }
    out.push_str("</annotations>\n");
    (out, counts)
}
