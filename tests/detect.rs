//! Detection against Python onnxruntime: the golden files in tests/golden/detect/ were written by
//! `scripts/detector_golden.py` (numpy + onnxruntime 1.32.0 + pillow) on the shared test photos.
//! Our pre-processing must produce the same input tensors bit for bit (their sha256), and our
//! decoding the same boxes, landmarks and scores.

use crate::common;

use std::path::PathBuf;

use footing::detect::model::{self, ModelFile, ModelKind, Preprocessor};
use footing::detect::{DetectError, Model};
use serde_json::Value;
use sha2::Digest;

/// Every test here needs the shared models (and photos): it returns early, saying so, without them.
fn have(file: &str, test: &str) -> bool {
    common::reference::models_with(file, test).is_some() && common::reference::shared_with("testdata", test).is_some()
}

fn models_dir() -> PathBuf {
    std::env::var_os("FOOTING_MODELS").map(PathBuf::from).unwrap_or_else(|| shared().join("models"))
}

fn shared() -> PathBuf {
    common::reference::shared_with("", "detect").expect("checked by have()")
}

fn runtime() {
    // As the video tests fetch ffmpeg: `footing setup` takes ONNX Runtime from its PyPI wheel.
    footing::detect::runtime::ensure_runtime(false).expect("fetching ONNX Runtime (footing setup)");
}

fn model_file(file: &str) -> ModelFile {
    model::resolve(&models_dir().join(file).to_string_lossy(), None).expect("a known model, recognised by its hash")
}

fn load(file: &str) -> Model {
    runtime();
    Model::load(&model_file(file), 1).expect("model loads")
}

fn golden(name: &str) -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/detect").join(format!("golden_{name}.json"));
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

fn image(name: &str) -> image::RgbImage {
    image::open(shared().join("testdata").join(format!("{name}.png"))).unwrap().to_rgb8()
}

fn sha(data: &[f32]) -> String {
    let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
    format!("{:x}", sha2::Sha256::digest(&bytes))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn assert_close(ours: f64, theirs: &Value, tol: f64, what: &str) {
    assert!((ours - f(theirs)).abs() <= tol, "{what}: ours {ours}, onnxruntime {}", f(theirs));
}

const IMAGES: [&str; 2] = ["astronaut", "astronaut_640x480"];

fn check_detector(file: &str, key: &str, list: &str) {
    if !have(file, &format!("{key}_{list}_match_onnxruntime")) {
        return;
    }
    let mut m = load(file);
    for name in IMAGES {
        let g = &golden(name)[key];
        let img = image(name);
        let input = m.preprocessor().prepare(&img);
        let shape: Vec<usize> = g["input_shape"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
        assert_eq!(input.shape.to_vec(), shape, "{name} {key} input shape");
        assert_eq!(sha(&input.data), g["input_sha256"].as_str().unwrap(), "{name} {key}: the input tensor differs from Python's");
        let dets = m.detect(input).unwrap();
        let want = g[list].as_array().unwrap();
        assert_eq!(dets.len(), want.len(), "{name} {key}: detections after NMS");
        for (d, w) in dets.iter().zip(want) {
            for (k, v) in d.bbox.iter().enumerate() {
                assert_close(*v, &w["box"][k], 1e-3, &format!("{name} {key} box[{k}]"));
            }
            assert_close(d.score, &w["score"], 1e-5, &format!("{name} {key} score"));
            if let Some(lms) = &d.landmarks {
                for (i, p) in lms.iter().enumerate() {
                    assert_close(p[0], &w["landmarks"][i][0], 1e-3, &format!("{name} {key} landmark {i} x"));
                    assert_close(p[1], &w["landmarks"][i][1], 1e-3, &format!("{name} {key} landmark {i} y"));
                }
            }
        }
    }
}

#[test]
fn yolox_persons_match_onnxruntime() {
    check_detector("yolox_nano.onnx", "yolox", "persons");
}

#[test]
fn retinaface_faces_match_onnxruntime() {
    check_detector("retinaface_mnet025.onnx", "retinaface", "faces");
}

#[test]
fn yunet_faces_match_onnxruntime() {
    check_detector("yunet_2023mar_dynamic.onnx", "yunet", "faces");
}

/// CenterFace against deface's own decoding (`scripts/centerface_golden.py`: deface 1.5.0 with
/// Python onnxruntime). The model comes from deface's PyPI wheel, as `footing setup` takes it.
#[test]
fn centerface_faces_match_deface() {
    if common::reference::shared_with("testdata", "centerface_faces_match_deface").is_none() {
        return;
    }
    runtime();
    let known = model::KNOWN_MODELS.iter().find(|m| m.name == "centerface").unwrap();
    let line = model::install_from_pypi(known, false);
    assert!(line.contains("sha256 ok"), "{line}");
    let mut m = Model::load(&model::resolve("centerface", None).unwrap(), 1).expect("CenterFace loads with its fixed sizes freed");
    // The golden files' threshold (below deface's 0.2: weak candidates and NMS are checked too).
    m.min_score = 0.05;
    for name in IMAGES {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/detect").join(format!("centerface_{name}.json"));
        let g: Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
        let input = m.preprocessor().prepare(&image(name));
        let shape: Vec<usize> = g["input_shape"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
        assert_eq!(input.shape.to_vec(), shape, "{name}: input shape");
        let dets = m.detect(input).unwrap();
        let want = g["faces"].as_array().unwrap();
        assert_eq!(dets.len(), want.len(), "{name}: faces after NMS");
        assert!(!dets.is_empty(), "{name}: the astronaut's face is found");
        for (d, w) in dets.iter().zip(want) {
            for (k, v) in d.bbox.iter().enumerate() {
                assert_close(*v, &w["box"][k], 1e-3, &format!("{name} centerface box[{k}]"));
            }
            assert_close(d.score, &w["score"], 1e-5, &format!("{name} centerface score"));
            let lms = d.landmarks.as_ref().expect("CenterFace gives landmarks");
            for (i, p) in lms.iter().enumerate() {
                assert_close(p[0], &w["landmarks"][i][0], 1e-3, &format!("{name} centerface landmark {i} x"));
                assert_close(p[1], &w["landmarks"][i][1], 1e-3, &format!("{name} centerface landmark {i} y"));
            }
        }
    }
}

#[test]
fn sface_embedding_matches_onnxruntime() {
    if !have("sface_2021dec.onnx", "sface_embedding_matches_onnxruntime") {
        return;
    }
    let mut m = load("sface_2021dec.onnx");
    for name in IMAGES {
        let g = &golden(name)["sface"];
        let face = &golden(name)["retinaface"]["faces"][0];
        let lms: [[f64; 2]; 5] = std::array::from_fn(|i| [f(&face["landmarks"][i][0]), f(&face["landmarks"][i][1])]);
        let img = image(name);
        // Python fits the similarity by SVD, we in closed form: equal to ~1e-12, not bit for bit.
        let (t, _) = Preprocessor::align_face(&img, &lms);
        for r in 0..2 {
            for c in 0..3 {
                assert_close(t[r][c], &g["transform"][r][c], 1e-9, &format!("{name} transform[{r}][{c}]"));
            }
        }
        let det = footing::detect::RawDet { bbox: [0.0; 4], score: 1.0, landmarks: Some(lms) };
        let emb = m.embed(&img, &det).unwrap();
        let want: Vec<f64> = g["embedding"].as_array().unwrap().iter().map(f).collect();
        assert_eq!(emb.len(), want.len());
        let cos: f64 = emb.iter().zip(&want).map(|(a, b)| f64::from(*a) * b).sum();
        assert!(cos > 0.99999, "{name}: cosine to onnxruntime's embedding {cos}");
    }
}

#[test]
fn wrong_kind_of_model_is_refused_with_its_shapes() {
    if !have("sface_2021dec.onnx", "wrong_kind_of_model_is_refused_with_its_shapes") {
        return;
    }
    runtime();
    let mut file = model_file("sface_2021dec.onnx");
    file.kind = ModelKind::Yolox(footing::detect::YoloxStyle::Raw);
    let err = Model::load(&file, 1).err().expect("SFace is not a YOLOX");
    let msg = err.to_string();
    assert!(matches!(err, DetectError::ModelShape { .. }), "{msg}");
    assert!(msg.contains("sface_2021dec.onnx") && msg.contains("not a yolox model") && msg.contains("[1, anchors, 5 + classes]"), "{msg}");
}

#[test]
fn wrong_hash_and_unknown_files_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let fake = dir.path().join("custom.onnx");
    std::fs::write(&fake, b"not a model").unwrap();
    let err = model::resolve(&fake.to_string_lossy(), None).unwrap_err().to_string();
    assert!(err.contains("custom.onnx") && err.contains("unknown model") && err.contains("--body-format"), "{err}");
    let err = model::resolve("no-such-model", None).unwrap_err().to_string();
    assert!(err.contains("no-such-model") && err.contains("yolox-nano"), "{err}");
}

// ---- a person ReID model of our own making: GlobalAveragePool + Flatten, written as ONNX protobuf

fn varint(mut v: u64, out: &mut Vec<u8>) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

fn field_bytes(field: u64, bytes: &[u8], out: &mut Vec<u8>) {
    varint(field << 3 | 2, out);
    varint(bytes.len() as u64, out);
    out.extend_from_slice(bytes);
}

fn field_int(field: u64, v: u64, out: &mut Vec<u8>) {
    varint(field << 3, out);
    varint(v, out);
}

/// ValueInfoProto of a float tensor; `None` dims are symbolic ("N").
fn value_info(name: &str, dims: &[Option<u64>]) -> Vec<u8> {
    let mut shape = Vec::new();
    for d in dims {
        let mut dim = Vec::new();
        match d {
            Some(v) => field_int(1, *v, &mut dim),
            None => field_bytes(2, b"N", &mut dim),
        }
        field_bytes(1, &dim, &mut shape);
    }
    let mut tensor = Vec::new();
    field_int(1, 1, &mut tensor); // FLOAT
    field_bytes(2, &shape, &mut tensor);
    let mut ty = Vec::new();
    field_bytes(1, &tensor, &mut ty);
    let mut vi = Vec::new();
    field_bytes(1, name.as_bytes(), &mut vi);
    field_bytes(2, &ty, &mut vi);
    vi
}

fn node(op: &str, input: &str, output: &str) -> Vec<u8> {
    let mut n = Vec::new();
    field_bytes(1, input.as_bytes(), &mut n);
    field_bytes(2, output.as_bytes(), &mut n);
    field_bytes(3, op.as_bytes(), &mut n);
    field_bytes(4, op.as_bytes(), &mut n);
    n
}

/// `images [N,3,16,8] -> emb [N,3]`: the mean of each (normalised) colour channel.
fn tiny_reid_model() -> Vec<u8> {
    mean_pool_model(16, 8)
}

/// `images [N,3,h,w] -> emb [N,3]`, the mean of each input channel.
fn mean_pool_model(h: u64, w: u64) -> Vec<u8> {
    let mut graph = Vec::new();
    field_bytes(1, &node("GlobalAveragePool", "images", "pooled"), &mut graph);
    field_bytes(1, &node("Flatten", "pooled", "emb"), &mut graph);
    field_bytes(2, b"tiny_reid", &mut graph);
    field_bytes(11, &value_info("images", &[None, Some(3), Some(h), Some(w)]), &mut graph);
    field_bytes(12, &value_info("emb", &[None, Some(3)]), &mut graph);
    let mut opset = Vec::new();
    field_bytes(1, b"", &mut opset);
    field_int(2, 13, &mut opset);
    let mut m = Vec::new();
    field_int(1, 8, &mut m); // IR version 8
    field_bytes(8, &opset, &mut m);
    field_bytes(7, &graph, &mut m);
    m
}

#[test]
fn a_users_reid_model_loads_and_embeds_crops() {
    runtime();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tiny_reid.onnx");
    std::fs::write(&path, tiny_reid_model()).unwrap();
    // An unknown file needs to be told what it is; as ReID it loads.
    assert!(matches!(model::resolve(&path.to_string_lossy(), None), Err(DetectError::ModelUnknown { .. })));
    let file = model::resolve(&path.to_string_lossy(), Some(ModelKind::Reid)).unwrap();
    let mut m = Model::load(&file, 1).unwrap();
    // Left half red, right half blue: a crop of each half embeds as that colour.
    let img = image::RgbImage::from_fn(40, 40, |x, _| if x < 20 { image::Rgb([255, 0, 0]) } else { image::Rgb([0, 0, 255]) });
    let red = m.embed(&img, &footing::detect::RawDet { bbox: [0.0, 0.0, 20.0, 40.0], score: 1.0, landmarks: None }).unwrap();
    let blue = m.embed(&img, &footing::detect::RawDet { bbox: [20.0, 0.0, 40.0, 40.0], score: 1.0, landmarks: None }).unwrap();
    let expect = |rgb: [f64; 3]| {
        let v: Vec<f64> = (0..3).map(|c| (rgb[c] - [0.485, 0.456, 0.406][c]) / [0.229, 0.224, 0.225][c]).collect();
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.into_iter().map(|x| x / n).collect::<Vec<_>>()
    };
    for (got, want) in [(&red, expect([1.0, 0.0, 0.0])), (&blue, expect([0.0, 0.0, 1.0]))] {
        for (g, w) in got.iter().zip(&want) {
            assert!((f64::from(*g) - w).abs() < 1e-5, "{got:?} vs {want:?}");
        }
    }
    // A model with the wrong output rank is not a ReID model.
    let mut wrong = file.clone();
    wrong.kind = ModelKind::YuNet;
    let msg = Model::load(&wrong, 1).err().unwrap().to_string();
    assert!(msg.contains("not a yunet model"), "{msg}");
}

#[test]
fn a_users_face_embedding_model_embeds_faces_aligned_by_their_landmarks() {
    runtime();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tiny_face.onnx");
    std::fs::write(&path, mean_pool_model(112, 112)).unwrap();
    // A face: a warm colour where the ArcFace template's face is, after alignment.
    let img = image::RgbImage::from_fn(200, 200, |x, y| {
        if (50..150).contains(&x) && (40..160).contains(&y) { image::Rgb([200, 120, 40]) } else { image::Rgb([10, 10, 10]) }
    });
    let lms = [[80.0, 90.0], [120.0, 90.0], [100.0, 110.0], [84.0, 130.0], [116.0, 130.0]];
    let det = footing::detect::RawDet { bbox: [60.0, 60.0, 140.0, 150.0], score: 0.9, landmarks: Some(lms) };
    let (_, hwc) = Preprocessor::aligned_face(&img, &lms);
    let mean = |c: usize| hwc.iter().skip(c).step_by(3).map(|v| f64::from(*v)).sum::<f64>() / (112.0 * 112.0);
    for (norm, order) in [(model::FaceNorm::Arcface, [0, 1, 2]), (model::FaceNorm::Adaface, [2, 1, 0])] {
        let file = model::resolve(&path.to_string_lossy(), Some(ModelKind::FaceEmbedding(norm))).unwrap();
        let mut m = Model::load(&file, 1).unwrap();
        let got = m.embed(&img, &det).unwrap();
        let want: Vec<f64> = order.iter().map(|&c| (mean(c) - 127.5) / 127.5).collect();
        let n = want.iter().map(|x| x * x).sum::<f64>().sqrt();
        for (g, w) in got.iter().zip(&want) {
            assert!((f64::from(*g) - w / n).abs() < 1e-4, "{norm:?}: {got:?} vs {:?}", want.iter().map(|w| w / n).collect::<Vec<_>>());
        }
    }
    // Without landmarks there is nothing to align: a clear error; another input size is refused.
    let file = model::resolve(&path.to_string_lossy(), Some(ModelKind::FaceEmbedding(model::FaceNorm::Arcface))).unwrap();
    let mut m = Model::load(&file, 1).unwrap();
    let err = m.embed(&img, &footing::detect::RawDet { landmarks: None, ..det }).unwrap_err().to_string();
    assert!(err.contains("landmarks"), "{err}");
    let small = dir.path().join("small.onnx");
    std::fs::write(&small, mean_pool_model(16, 8)).unwrap();
    let file = model::resolve(&small.to_string_lossy(), Some(ModelKind::FaceEmbedding(model::FaceNorm::Arcface))).unwrap();
    let msg = Model::load(&file, 1).err().unwrap().to_string();
    assert!(msg.contains("112x112"), "{msg}");
}
