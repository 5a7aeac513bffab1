//! Scripted scenes: actors moving between waypoints, and the sample scene whose choreography
//! produces each failure event of the study's taxonomy.

use crate::generate::Rng;
use crate::model::{Role, SequenceMeta, Tag, TagCategory, TagTarget};

use super::Placement;

#[derive(Clone, Debug)]
pub struct Waypoint {
    pub frame: u32,
    /// Image x of the sprite's centre column.
    pub cx: f64,
    pub top: f64,
    pub scale: f64,
}

#[derive(Clone, Debug)]
pub struct Actor {
    pub name: String,
    pub role: Role,
    pub tint: [f64; 3],
    /// Larger is nearer the camera.
    pub depth: f64,
    /// On screen from the first to the last waypoint, linearly between them.
    pub path: Vec<Waypoint>,
    /// Sideways wobble (amplitude px, period frames): nonlinear motion.
    pub wobble: Option<(f64, f64)>,
    /// Frames (inclusive ranges) in which the actor is off stage even if the path covers them.
    pub absent: Vec<(u32, u32)>,
}

#[derive(Clone, Debug)]
pub struct Script {
    pub name: String,
    pub frames: u32,
    pub fps: f64,
    pub seed: u64,
    pub actors: Vec<Actor>,
    /// Events the choreography is built to produce (ids are assigned when written).
    pub events: Vec<Tag>,
    pub meta: SequenceMeta,
}

impl Actor {
    fn at(&self, f: u32) -> Option<(f64, f64, f64, bool)> {
        if self.absent.iter().any(|(a, b)| (*a..=*b).contains(&f)) {
            return None;
        }
        let first = self.path.first()?;
        let last = self.path.last()?;
        if f < first.frame || f > last.frame {
            return None;
        }
        let i = self.path.iter().rposition(|w| w.frame <= f).expect("f ≥ first");
        let a = &self.path[i];
        let (cx, top, scale, dir) = match self.path.get(i + 1) {
            Some(b) if b.frame > a.frame => {
                let t = f64::from(f - a.frame) / f64::from(b.frame - a.frame);
                let mix = |p: f64, q: f64| p + (q - p) * t;
                (mix(a.cx, b.cx), mix(a.top, b.top), mix(a.scale, b.scale), b.cx - a.cx)
            }
            _ => (a.cx, a.top, a.scale, 0.0),
        };
        let wob = self.wobble.map_or(0.0, |(amp, period)| amp * (std::f64::consts::TAU * f64::from(f) / period).sin());
        Some((cx + wob, top, scale, dir < 0.0))
    }
}

impl Script {
    /// Where every actor on stage is at frame `f`.
    pub fn placements(&self, f: u32) -> Vec<Placement> {
        self.actors
            .iter()
            .enumerate()
            .filter_map(|(i, a)| {
                let (cx, top, scale, flip) = a.at(f)?;
                Some(Placement { actor: i, left: cx - 256.0 * scale, top, scale, depth: a.depth, flip })
            })
            .collect()
    }
}

fn wp(frame: u32, cx: f64, top: f64, scale: f64) -> Waypoint {
    Waypoint { frame, cx, top, scale }
}

fn tag(category: TagCategory, first: u32, last: u32, persons: &[u32], note: &str) -> Tag {
    Tag { id: 0, category, first_frame: first, last_frame: last, persons: persons.to_vec(), target: TagTarget::Both, note: note.into() }
}

/// The bundled sample: 20 s at 25 fps, two main actors and three bystanders, with a prolonged
/// occlusion, an exit and return, a U-turn while hidden, a crossing with heavy overlap,
/// nonlinear motion and boxes cut by the image edge. `seed` varies the actors' looks and sway.
pub fn sample_script(seed: u64, frames: u32) -> Script {
    let mut rng = Rng::new(seed);
    let mut tint = || [rng.range(0.8, 1.15), rng.range(0.8, 1.15), rng.range(0.8, 1.15)];
    // The choreography is written for 500 frames and stretched to `frames`.
    let k = f64::from(frames) / 500.0;
    let t = |f: u32| ((f64::from(f) * k).round() as u32).min(frames.saturating_sub(1));
    let actors = vec![
        Actor {
            name: "Ana".into(),
            role: Role::MainActor,
            tint: tint(),
            depth: 2.0,
            path: vec![wp(t(0), 220.0, 95.0, 0.74), wp(t(499), 235.0, 95.0, 0.74)],
            wobble: Some((6.0, 90.0)),
            absent: vec![],
        },
        Actor {
            name: "Ben".into(),
            role: Role::MainActor,
            tint: tint(),
            depth: 2.0,
            path: vec![
                wp(t(0), 470.0, 105.0, 0.70),
                wp(t(180), 470.0, 105.0, 0.70),
                wp(t(235), 790.0, 105.0, 0.70),
                wp(t(300), 790.0, 105.0, 0.70),
                wp(t(355), 480.0, 105.0, 0.70),
                wp(t(499), 480.0, 105.0, 0.70),
            ],
            wobble: None,
            absent: vec![],
        },
        Actor {
            name: "Cleo".into(),
            role: Role::Bystander,
            tint: tint(),
            depth: 3.0,
            path: vec![wp(t(60), 820.0, 60.0, 0.84), wp(t(270), -220.0, 60.0, 0.84)],
            wobble: None,
            absent: vec![],
        },
        Actor {
            name: "Dev".into(),
            role: Role::Bystander,
            tint: tint(),
            depth: 1.0,
            path: vec![
                wp(t(90), -140.0, 150.0, 0.5),
                wp(t(170), 235.0, 150.0, 0.5),
                wp(t(260), -140.0, 150.0, 0.5),
                wp(t(330), -140.0, 150.0, 0.5),
                wp(t(470), 780.0, 150.0, 0.5),
            ],
            wobble: Some((45.0, 45.0)),
            absent: vec![(t(261), t(329))],
        },
        Actor {
            name: "Eve".into(),
            role: Role::Bystander,
            tint: tint(),
            depth: 1.2,
            path: vec![wp(t(360), 780.0, 145.0, 0.52), wp(t(480), -140.0, 145.0, 0.52)],
            wobble: None,
            absent: vec![],
        },
    ];
    let events = vec![
        tag(TagCategory::InOutScreen, t(180), t(355), &[2], "Ben walks out to the right and comes back"),
        tag(TagCategory::Fragmentation, t(190), t(235), &[2], "Ben's box is cut by the right image edge"),
        tag(TagCategory::UTurn, t(150), t(190), &[4], "Dev turns round while hidden behind Ana"),
        tag(TagCategory::NonlinearMotion, t(330), t(470), &[4], "Dev zig-zags across the room"),
        tag(TagCategory::IdTakeover, t(395), t(440), &[4, 5], "Dev and Eve cross with heavy overlap"),
    ];
    Script {
        name: "sample".into(),
        frames,
        fps: 25.0,
        seed,
        actors,
        events,
        meta: SequenceMeta {
            category: "2-Crowded".into(),
            main_actors: 2,
            bystanders: 3,
            notes: "Synthetic sample scene made by `footing synth`: one public-domain photo (NASA astronaut) composited as five people.".into(),
        },
    }
}
