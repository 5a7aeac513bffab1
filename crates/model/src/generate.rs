//! Generated annotations (no pixels) for tests, benchmarks and the outside format checks:
//! deterministic for a seed, with every feature the formats must carry (interpolation, gaps,
//! occlusion flags, detector sources, tags, identities with body and face).

use crate::model::{BBox, Dataset, Keyframe, Person, Role, Sequence, Source, Tag, TagCategory, TagTarget, Target, Track};

/// A small deterministic generator (SplitMix64), so tests need no `rand`.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed ^ 0x9E37_79B9_7F4A_7C15)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in lo..hi (hi exclusive).
    pub fn below(&mut self, lo: u32, hi: u32) -> u32 {
        lo + (self.next_u64() % u64::from(hi.saturating_sub(lo).max(1))) as u32
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

#[derive(Clone, Debug)]
pub struct Spec {
    pub sequences: u32,
    pub frames: u32,
    pub persons: u32,
    /// Keyframe every this many frames (1 = every frame a keyframe, as detector output is).
    pub key_every: u32,
    pub width: u32,
    pub height: u32,
    pub seed: u64,
}

impl Default for Spec {
    fn default() -> Self {
        Self { sequences: 1, frames: 500, persons: 5, key_every: 5, width: 640, height: 480, seed: 1 }
    }
}

/// A dataset following `spec`.
pub fn dataset(spec: &Spec) -> Dataset {
    let mut rng = Rng::new(spec.seed);
    let sequences = (0..spec.sequences).map(|i| sequence(spec, &format!("gen-{:02}", i + 1), &mut rng)).collect();
    Dataset { name: "generated".into(), sequences }
}

fn sequence(spec: &Spec, name: &str, rng: &mut Rng) -> Sequence {
    let mut seq = Sequence::new(name, spec.width, spec.height, spec.frames, 25.0);
    seq.meta.category = crate::model::CATEGORY_PRESETS[rng.below(0, 7) as usize].to_string();
    seq.meta.main_actors = 1 + rng.below(0, 2);
    seq.meta.bystanders = spec.persons.saturating_sub(seq.meta.main_actors);
    let (w, h) = (f64::from(spec.width), f64::from(spec.height));
    for id in 1..=spec.persons {
        let mut body = Vec::new();
        let mut face = Vec::new();
        let (mut x, mut y) = (rng.range(-0.1 * w, 0.9 * w), rng.range(0.1 * h, 0.4 * h));
        let (bw, bh) = (rng.range(0.08, 0.2) * w, rng.range(0.4, 0.8) * h);
        let (mut vx, mut vy) = (rng.range(-3.0, 3.0), rng.range(-0.5, 0.5));
        let detector = rng.chance(0.3);
        let mut f = rng.below(0, spec.frames / 10 + 1);
        let mut hidden_until = 0;
        while f < spec.frames {
            if f >= hidden_until && rng.chance(0.01) {
                // Leave view for a while: an outside keyframe, then back later.
                body.push(Keyframe::outside(f, BBox::new(round2(x), round2(y), round2(bw), round2(bh))));
                face.push(Keyframe::outside(f, BBox::new(round2(x + bw * 0.3), round2(y), round2(bw * 0.4), round2(bh * 0.15))));
                hidden_until = f + rng.below(5, 60);
                f = hidden_until;
                continue;
            }
            let occluded = rng.chance(0.1);
            let source =
                if detector { Source::Detector { model: "yolox_nano".into(), score: (rng.range(0.3, 1.0) * 1000.0).round() / 1000.0 } } else { Source::Manual };
            let b = BBox::new(round2(x), round2(y), round2(bw), round2(bh));
            body.push(Keyframe { frame: f, bbox: b, occluded, outside: false, source: source.clone() });
            if rng.chance(0.9) {
                let fb = BBox::new(round2(x + bw * 0.3), round2(y + bh * 0.02), round2(bw * 0.4), round2(bh * 0.15));
                face.push(Keyframe { frame: f, bbox: fb, occluded: occluded && rng.chance(0.5), outside: false, source });
            }
            let step = if spec.key_every <= 1 { 1 } else { rng.below(1, 2 * spec.key_every) };
            x += vx * f64::from(step);
            y += vy * f64::from(step);
            if rng.chance(0.05) {
                vx = -vx;
            }
            if x < -0.2 * w || x > 1.1 * w {
                vx = -vx;
            }
            vy = vy.clamp(-1.0, 1.0);
            f += step;
        }
        let role = if id <= seq.meta.main_actors { Role::MainActor } else { Role::Bystander };
        let mut p = Person { id, role, body: Some(Track::new(body)), face: Some(Track::new(face)), ..Person::default() };
        for t in Target::ALL {
            // Drop outside keyframes that open a track or follow another outside keyframe.
            if let Some(track) = p.track_slot(t).as_mut() {
                let mut kept: Vec<Keyframe> = Vec::with_capacity(track.keyframes.len());
                for k in track.keyframes.drain(..) {
                    if k.outside && kept.last().is_none_or(|l| l.outside) {
                        continue;
                    }
                    kept.push(k);
                }
                while kept.last().is_some_and(|k| k.outside) {
                    kept.pop();
                }
                track.keyframes = kept;
            }
        }
        p.prune_empty();
        seq.persons.push(p);
    }
    for id in 1..=(spec.frames / 200).clamp(1, 20) {
        let first = rng.below(0, spec.frames);
        let last = (first + rng.below(0, 60)).min(spec.frames - 1);
        let category = TagCategory::PRESETS[rng.below(0, 6) as usize].clone();
        let persons = vec![rng.below(1, spec.persons + 1)];
        seq.tags.push(Tag { id, category, first_frame: first, last_frame: last, persons, target: TagTarget::Both, note: String::new() });
    }
    seq
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}
