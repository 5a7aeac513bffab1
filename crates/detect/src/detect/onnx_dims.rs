//! Free the fixed sizes an ONNX file declares for its graph's inputs and outputs.
//!
//! Some fully convolutional detectors are exported with a fixed input size they do not need
//! (CenterFace as shipped in deface declares `10×3×32×32`), and ONNX Runtime refuses any other
//! size. deface rewrites the declared shapes with the `onnx` Python package before opening the
//! model; this does the same on the protobuf bytes in memory, so the file on disk stays the one
//! whose hash is pinned. Only the named tensors' `dim` entries change (every one except the
//! channel axis becomes a named free dimension); every other byte is copied as it was.

/// A protobuf field: its number, wire type, and the bytes of its value (for length-delimited
/// fields the payload, otherwise the raw value bytes), with the whole field's span.
struct Field<'a> {
    number: u64,
    wire: u8,
    payload: &'a [u8],
    whole: &'a [u8],
}

fn read_varint(buf: &[u8], pos: &mut usize) -> Result<u64, String> {
    let mut v = 0u64;
    for shift in (0..64).step_by(7) {
        let b = *buf.get(*pos).ok_or("a varint runs past the end")?;
        *pos += 1;
        v |= u64::from(b & 0x7f) << shift;
        if b & 0x80 == 0 {
            return Ok(v);
        }
    }
    Err("a varint longer than 10 bytes".into())
}

fn fields(buf: &[u8]) -> Result<Vec<Field<'_>>, String> {
    let mut out = Vec::new();
    let mut pos = 0;
    while pos < buf.len() {
        let start = pos;
        let key = read_varint(buf, &mut pos)?;
        let (number, wire) = (key >> 3, (key & 7) as u8);
        let value_start = pos;
        let payload_start = match wire {
            0 => {
                read_varint(buf, &mut pos)?;
                value_start
            }
            1 => {
                pos += 8;
                value_start
            }
            5 => {
                pos += 4;
                value_start
            }
            2 => {
                let len = usize::try_from(read_varint(buf, &mut pos)?).map_err(|_| "a length too large")?;
                let s = pos;
                pos = pos.checked_add(len).ok_or("a length too large")?;
                s
            }
            w => return Err(format!("wire type {w} (field {number}) is not used by ONNX")),
        };
        if pos > buf.len() {
            return Err(format!("field {number} runs past the end"));
        }
        out.push(Field { number, wire, payload: &buf[payload_start..pos], whole: &buf[start..pos] });
    }
    Ok(out)
}

fn put_varint(mut v: u64, out: &mut Vec<u8>) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

fn put_bytes(number: u64, bytes: &[u8], out: &mut Vec<u8>) {
    put_varint(number << 3 | 2, out);
    put_varint(bytes.len() as u64, out);
    out.extend_from_slice(bytes);
}

/// What becomes of one field of a message being rewritten.
enum Edit {
    Keep,
    Drop,
    /// The new payload of a length-delimited field.
    Replace(Vec<u8>),
}

/// Rewrite the fields of `msg` with `f`; kept fields are copied byte for byte.
fn edit_fields(msg: &[u8], mut f: impl FnMut(&Field) -> Result<Edit, String>) -> Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(msg.len());
    for field in fields(msg)? {
        match f(&field)? {
            Edit::Replace(new) => put_bytes(field.number, &new, &mut out),
            Edit::Keep => out.extend_from_slice(field.whole),
            Edit::Drop => {}
        }
    }
    Ok(out)
}

/// Rewrite the fields of `msg` with `f` (which returns `None` to keep one as it was, or the new
/// payload of a length-delimited field).
fn map_fields(msg: &[u8], mut f: impl FnMut(&Field) -> Result<Option<Vec<u8>>, String>) -> Result<Vec<u8>, String> {
    edit_fields(msg, |field| Ok(f(field)?.map_or(Edit::Keep, Edit::Replace)))
}

// Field numbers of onnx.proto3.
const MODEL_GRAPH: u64 = 7;
const GRAPH_INITIALIZER: u64 = 5;
const GRAPH_INPUT: u64 = 11;
const GRAPH_OUTPUT: u64 = 12;
const GRAPH_VALUE_INFO: u64 = 13;
const TENSOR_NAME: u64 = 8;
const VALUE_INFO_NAME: u64 = 1;
const VALUE_INFO_TYPE: u64 = 2;
const TYPE_TENSOR: u64 = 1;
const TENSOR_SHAPE: u64 = 2;
const SHAPE_DIM: u64 = 1;
const DIM_PARAM: u64 = 2;

/// The shape with every axis but axis 1 (channels) a free dimension named `<tensor>_d<axis>`.
fn free_shape(tensor: &str, shape: &[u8]) -> Result<Vec<u8>, String> {
    let mut axis = 0usize;
    map_fields(shape, |f| {
        if f.number != SHAPE_DIM || f.wire != 2 {
            return Ok(None);
        }
        let this = axis;
        axis += 1;
        if this == 1 {
            return Ok(None);
        }
        let mut dim = Vec::new();
        put_bytes(DIM_PARAM, format!("{tensor}_d{this}").as_bytes(), &mut dim);
        Ok(Some(dim))
    })
}

fn free_value_info(info: &[u8], names: &[&str]) -> Result<Option<Vec<u8>>, String> {
    let name = fields(info)?.into_iter().find(|f| f.number == VALUE_INFO_NAME && f.wire == 2).map(|f| String::from_utf8_lossy(f.payload).into_owned());
    let Some(name) = name.filter(|n| names.contains(&n.as_str())) else { return Ok(None) };
    map_field(info, VALUE_INFO_TYPE, |ty| map_field(ty, TYPE_TENSOR, |t| map_field(t, TENSOR_SHAPE, |shape| free_shape(&name, shape)))).map(Some)
}

/// `msg` with every length-delimited field `number` replaced by `g(its payload)`.
fn map_field(msg: &[u8], number: u64, g: impl Fn(&[u8]) -> Result<Vec<u8>, String>) -> Result<Vec<u8>, String> {
    map_fields(msg, |f| if f.number == number && f.wire == 2 { g(f.payload).map(Some) } else { Ok(None) })
}

/// `model` (an ONNX file's bytes) with the named graph inputs and outputs free in every axis but
/// the channel axis. Names the graph lacks are ignored.
pub fn free_dims(model: &[u8], names: &[&str]) -> Result<Vec<u8>, String> {
    map_fields(model, |f| {
        if f.number != MODEL_GRAPH || f.wire != 2 {
            return Ok(None);
        }
        map_fields(f.payload, |g| if matches!(g.number, GRAPH_INPUT | GRAPH_OUTPUT) && g.wire == 2 { free_value_info(g.payload, names) } else { Ok(None) })
            .map(Some)
    })
}

/// The `name` field of a ValueInfoProto (field 1) or TensorProto (field 8).
fn name_field(msg: &[u8], number: u64) -> Result<Option<String>, String> {
    Ok(fields(msg)?.into_iter().find(|f| f.number == number && f.wire == 2).map(|f| String::from_utf8_lossy(f.payload).into_owned()))
}

/// `info` with its shape's axes named where `names` has a name (the others kept as they are).
fn name_axes(info: &[u8], names: &[Option<String>]) -> Result<Vec<u8>, String> {
    map_field(info, VALUE_INFO_TYPE, |ty| {
        map_field(ty, TYPE_TENSOR, |t| {
            map_field(t, TENSOR_SHAPE, |shape| {
                let mut axis = 0usize;
                map_fields(shape, |f| {
                    if f.number != SHAPE_DIM || f.wire != 2 {
                        return Ok(None);
                    }
                    axis += 1;
                    Ok(names.get(axis - 1).cloned().flatten().map(|name| {
                        let mut dim = Vec::new();
                        put_bytes(DIM_PARAM, name.as_bytes(), &mut dim);
                        dim
                    }))
                })
            })
        })
    })
}

fn edit_graph(model: &[u8], f: impl Fn(&[u8]) -> Result<Vec<u8>, String>) -> Result<Vec<u8>, String> {
    map_fields(model, |m| if m.number == MODEL_GRAPH && m.wire == 2 { f(m.payload).map(Some) } else { Ok(None) })
}

/// YuNet 2023mar as OpenCV's zoo ships it declares 640×640 throughout; free it for any input size
/// the way the `yunet_2023mar_dynamic` file is made: the inner shapes (`value_info`) dropped, the
/// input `B×3×H×W`, each output `{cls,obj,bbox,kps}_<stride>` `B×N_<stride>×c`.
pub fn free_yunet(model: &[u8]) -> Result<Vec<u8>, String> {
    edit_graph(model, |graph| {
        edit_fields(graph, |g| {
            Ok(match (g.number, g.wire) {
                (GRAPH_VALUE_INFO, 2) => Edit::Drop,
                (GRAPH_INPUT, 2) => Edit::Replace(name_axes(g.payload, &[Some("B".into()), None, Some("H".into()), Some("W".into())])?),
                (GRAPH_OUTPUT, 2) => {
                    let name = name_field(g.payload, VALUE_INFO_NAME)?.unwrap_or_default();
                    let stride = name.split('_').nth(1).ok_or_else(|| format!("output '{name}' is not <kind>_<stride>"))?;
                    Edit::Replace(name_axes(g.payload, &[Some("B".into()), Some(format!("N_{stride}")), None])?)
                }
                _ => Edit::Keep,
            })
        })
    })
}

/// `model` without the graph inputs that are only its initializers (older exporters list every
/// weight as an input too; ONNX Runtime then treats them as overridable and folds nothing).
pub fn drop_initializer_inputs(model: &[u8]) -> Result<Vec<u8>, String> {
    edit_graph(model, |graph| {
        let mut weights = std::collections::HashSet::new();
        for f in fields(graph)?.iter().filter(|f| f.number == GRAPH_INITIALIZER && f.wire == 2) {
            weights.extend(name_field(f.payload, TENSOR_NAME)?);
        }
        edit_fields(graph, |g| {
            let weight = g.number == GRAPH_INPUT && g.wire == 2 && name_field(g.payload, VALUE_INFO_NAME)?.is_some_and(|n| weights.contains(&n));
            Ok(if weight { Edit::Drop } else { Edit::Keep })
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value_info(name: &str, dims: &[u64]) -> Vec<u8> {
        let mut shape = Vec::new();
        for d in dims {
            let mut dim = Vec::new();
            put_varint(1 << 3, &mut dim);
            put_varint(*d, &mut dim);
            put_bytes(SHAPE_DIM, &dim, &mut shape);
        }
        let mut tensor = Vec::new();
        put_varint(1 << 3, &mut tensor);
        put_varint(1, &mut tensor); // elem_type float
        put_bytes(TENSOR_SHAPE, &shape, &mut tensor);
        let mut ty = Vec::new();
        put_bytes(TYPE_TENSOR, &tensor, &mut ty);
        let mut info = Vec::new();
        put_bytes(VALUE_INFO_NAME, name.as_bytes(), &mut info);
        put_bytes(VALUE_INFO_TYPE, &ty, &mut info);
        info
    }

    fn model(inputs: &[Vec<u8>]) -> Vec<u8> {
        let mut graph = Vec::new();
        put_bytes(2, b"g", &mut graph);
        for i in inputs {
            put_bytes(GRAPH_INPUT, i, &mut graph);
        }
        let mut m = Vec::new();
        put_varint(1 << 3, &mut m);
        put_varint(4, &mut m); // ir_version
        put_bytes(MODEL_GRAPH, &graph, &mut m);
        m
    }

    #[test]
    fn only_the_named_tensor_changes_and_its_channel_axis_stays() {
        let m = model(&[value_info("input.1", &[10, 3, 32, 32]), value_info("weight", &[16, 3, 3, 3])]);
        assert_eq!(free_dims(&m, &["absent"]).unwrap(), m, "nothing named: every byte as it was");
        let freed = free_dims(&m, &["input.1"]).unwrap();
        let want = {
            let mut shape = Vec::new();
            for (i, d) in [None, Some(3u64), None, None].iter().enumerate() {
                let mut dim = Vec::new();
                match d {
                    Some(v) => {
                        put_varint(1 << 3, &mut dim);
                        put_varint(*v, &mut dim);
                    }
                    None => put_bytes(DIM_PARAM, format!("input.1_d{i}").as_bytes(), &mut dim),
                }
                put_bytes(SHAPE_DIM, &dim, &mut shape);
            }
            let mut tensor = Vec::new();
            put_varint(1 << 3, &mut tensor);
            put_varint(1, &mut tensor);
            put_bytes(TENSOR_SHAPE, &shape, &mut tensor);
            let mut ty = Vec::new();
            put_bytes(TYPE_TENSOR, &tensor, &mut ty);
            let mut info = Vec::new();
            put_bytes(VALUE_INFO_NAME, b"input.1", &mut info);
            put_bytes(VALUE_INFO_TYPE, &ty, &mut info);
            model(&[info, value_info("weight", &[16, 3, 3, 3])])
        };
        assert_eq!(freed, want);
    }

    #[test]
    fn weights_listed_as_inputs_are_dropped_and_the_data_input_kept() {
        let mut weight = Vec::new();
        put_bytes(TENSOR_NAME, b"w", &mut weight);
        let m = model(&[value_info("data", &[1, 3, 112, 112]), value_info("w", &[16, 3, 3, 3])]);
        // The same model with `w` as an initializer after its inputs.
        let with_init = edit_graph(&m, |g| {
            let mut g = g.to_vec();
            put_bytes(GRAPH_INITIALIZER, &weight, &mut g);
            Ok(g)
        })
        .unwrap();
        let want = edit_graph(&model(&[value_info("data", &[1, 3, 112, 112])]), |g| {
            let mut g = g.to_vec();
            put_bytes(GRAPH_INITIALIZER, &weight, &mut g);
            Ok(g)
        })
        .unwrap();
        assert_eq!(drop_initializer_inputs(&with_init).unwrap(), want);
        assert_eq!(drop_initializer_inputs(&m).unwrap(), m, "no initializers: nothing dropped");
    }

    #[test]
    fn yunet_axes_are_named_and_inner_shapes_dropped() {
        let m = edit_graph(&model(&[value_info("input", &[1, 3, 640, 640])]), |g| {
            let mut g = g.to_vec();
            put_bytes(GRAPH_OUTPUT, &value_info("cls_8", &[1, 6400, 1]), &mut g);
            put_bytes(GRAPH_VALUE_INFO, &value_info("inner", &[1, 16, 320, 320]), &mut g);
            Ok(g)
        })
        .unwrap();
        let freed = free_yunet(&m).unwrap();
        let graph = fields(&freed).unwrap().into_iter().find(|f| f.number == MODEL_GRAPH).unwrap().payload.to_vec();
        let parts = fields(&graph).unwrap();
        assert!(parts.iter().all(|f| f.number != GRAPH_VALUE_INFO), "value_info dropped");
        let dims = |info: &[u8]| -> Vec<String> {
            let ty = fields(info).unwrap().into_iter().find(|f| f.number == VALUE_INFO_TYPE).unwrap().payload.to_vec();
            let t = fields(&ty).unwrap().into_iter().find(|f| f.number == TYPE_TENSOR).unwrap().payload.to_vec();
            let shape = fields(&t).unwrap().into_iter().find(|f| f.number == TENSOR_SHAPE).unwrap().payload.to_vec();
            fields(&shape)
                .unwrap()
                .iter()
                .map(|d| {
                    let inner = fields(d.payload).unwrap();
                    match inner.iter().find(|f| f.number == DIM_PARAM) {
                        Some(p) => String::from_utf8_lossy(p.payload).into_owned(),
                        None => format!("{}", read_varint(inner[0].payload, &mut 0).unwrap()),
                    }
                })
                .collect()
        };
        let input = parts.iter().find(|f| f.number == GRAPH_INPUT).unwrap().payload;
        let output = parts.iter().find(|f| f.number == GRAPH_OUTPUT).unwrap().payload;
        assert_eq!(dims(input), ["B", "3", "H", "W"]);
        assert_eq!(dims(output), ["B", "N_8", "1"]);
    }

    #[test]
    fn truncated_bytes_are_an_error_not_a_panic() {
        let m = model(&[value_info("input.1", &[1, 3, 32, 32])]);
        for cut in 1..m.len() {
            let _ = free_dims(&m[..cut], &["input.1"]);
        }
        assert!(free_dims(&m[..m.len() - 1], &["input.1"]).is_err());
    }
}
