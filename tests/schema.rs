//! Real project files validate against `schemas/project.schema.json`, and broken ones do not.

use crate::common;

use serde_json::Value;

fn validator() -> jsonschema::Validator {
    let schema: Value = serde_json::from_str(include_str!("../schemas/project.schema.json")).unwrap();
    jsonschema::validator_for(&schema).unwrap()
}

#[test]
fn saved_projects_follow_the_schema() {
    let v = validator();
    let ds = common::generated(300, 5, 21);
    let doc: Value = serde_json::from_slice(&footing::project::to_json(&ds)).unwrap();
    let errors: Vec<String> = v.iter_errors(&doc).map(|e| e.to_string()).collect();
    assert!(errors.is_empty(), "{errors:?}");
}

#[test]
fn the_schema_rejects_what_the_loader_rejects() {
    let v = validator();
    let ds = common::generated(50, 2, 2);
    let mut doc: Value = serde_json::from_slice(&footing::project::to_json(&ds)).unwrap();
    doc["dataset"]["sequences"][0]["persons"][0]["body"]["keyframes"][0]["w"] = Value::from(-1.0);
    assert!(!v.is_valid(&doc));
    let mut doc2: Value = serde_json::from_slice(&footing::project::to_json(&ds)).unwrap();
    doc2["version"] = Value::from(2);
    assert!(!v.is_valid(&doc2));
}
