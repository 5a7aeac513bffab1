//! The stages of `footing eval` on MOT17 timed alone: one thread, the files already in memory,
//! each stage over all sequences (the 7 distinct ground truths, the 21 tracker files).
//! Prints the first round (fresh memory, as a process meets it) and the best of ROUNDS, in ms:
//! [parse GT, preprocess GT, parse trackers, against, metrics].
//!
//! usage: cargo run --release --example eval_stages -- SHARED/outside/mot/MOT17-MPNTrack [ROUNDS]
use footing::eval;
use footing::formats::mot::{self, MotBenchmark, Reading};
use std::path::{Path, PathBuf};
use std::time::Instant;

fn main() {
    let root = PathBuf::from(std::env::args().nth(1).expect("root"));
    let rounds: usize = std::env::args().nth(2).map_or(7, |s| s.parse().unwrap());
    let gtdir = root.join("gt/mot_challenge/MOT17-train");
    let trdir = root.join("trackers/mot_challenge/MOT17-train/MPNTrack/data");
    let mut seqs: Vec<String> =
        std::fs::read_dir(&gtdir).unwrap().flatten().filter(|e| e.path().is_dir()).map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    seqs.sort();
    let gts: Vec<(Vec<u8>, usize)> = seqs
        .iter()
        .map(|s| {
            let ini = std::fs::read_to_string(gtdir.join(s).join("seqinfo.ini")).unwrap();
            let len = ini.lines().find_map(|l| l.strip_prefix("seqLength=")).unwrap().trim().parse().unwrap();
            (std::fs::read(gtdir.join(s).join("gt/gt.txt")).unwrap(), len)
        })
        .collect();
    let trs: Vec<Vec<u8>> = seqs.iter().map(|s| std::fs::read(trdir.join(format!("{s}.txt"))).unwrap()).collect();
    let p = Path::new("x");
    let mut best = [f64::INFINITY; 5];
    for round in 0..rounds {
        let mut t = [0.0; 5];
        let c = Instant::now();
        let gr: Vec<_> =
            gts.iter().step_by(3).map(|(b, _)| mot::MotReader::new(Reading::TrackEvalFolder { min_columns: 8 }).parse::<mot::BoxRow>(b, p).unwrap()).collect();
        t[0] = c.elapsed().as_secs_f64();
        let c = Instant::now();
        let g: Vec<_> = gr.iter().zip(gts.iter().step_by(3)).map(|(r, (_, len))| eval::GroundTruth::new(r, *len, Some(MotBenchmark::Mot17)).unwrap()).collect();
        t[1] = c.elapsed().as_secs_f64();
        let c = Instant::now();
        let tr: Vec<_> = trs.iter().map(|b| mot::MotReader::new(Reading::TrackEvalFolder { min_columns: 7 }).parse::<mot::BoxRow>(b, p).unwrap()).collect();
        t[2] = c.elapsed().as_secs_f64();
        let c = Instant::now();
        let d: Vec<_> = tr.iter().enumerate().map(|(i, r)| g[i / 3].against(r).unwrap()).collect();
        t[3] = c.elapsed().as_secs_f64();
        let c = Instant::now();
        let res: Vec<_> = d.iter().zip(&seqs).map(|(d, s)| eval::evaluate(s, d)).collect();
        t[4] = c.elapsed().as_secs_f64();
        std::hint::black_box(&res);
        for k in 0..5 {
            best[k] = best[k].min(t[k]);
        }
        if round == 0 {
            println!("first: {:?} sum {:.1}", t.map(|x| (x * 1e4).round() / 10.0), t.iter().sum::<f64>() * 1e3);
        }
    }
    println!("best : {:?} sum {:.1}", best.map(|x| (x * 1e4).round() / 10.0), best.iter().sum::<f64>() * 1e3);
}
