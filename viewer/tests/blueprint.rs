//! The blueprint travels in the `.rrd` file, activated, with a 3D view whose camera tracks the
//! aircraft and time-series views on the `sim_time` timeline.

use std::fs::File;
use std::io::BufReader;

use re_log_encoding::DecoderApp;
use rerun::log::{Chunk, LogMsg};
use rerun::StoreKind;
use runway_friction_viewer::{AircraftShape, LandingRecording, RunwayInfo};

#[test]
fn blueprint_is_in_the_file_and_activated() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("runway-friction-viewer-bp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bp.rrd");
    let rec = LandingRecording::create(
        &path,
        "runway_friction_test",
        &RunwayInfo {
            length_m: 2500.0,
            width_m: 45.0,
            surface: "dry".into(),
        },
        &AircraftShape {
            gear_contact_body_m: [[12.0, 0.0, 3.0], [-1.0, -3.5, 3.0], [-1.0, 3.5, 3.0]],
            fuselage_length_m: 35.0,
            wing_span_m: 33.0,
        },
    )
    .unwrap();
    rec.finish().unwrap();

    let mut blueprint_entities = Vec::new();
    let mut activated = None;
    let mut blueprint_store = None;
    for msg in DecoderApp::decode_lazy(BufReader::new(File::open(&path).unwrap())) {
        match msg.unwrap() {
            LogMsg::ArrowMsg(store, arrow) if store.kind() == StoreKind::Blueprint => {
                blueprint_store = Some(store.clone());
                let chunk = Chunk::from_arrow_msg(&arrow).unwrap();
                blueprint_entities.push(chunk.entity_path().to_string());
            }
            LogMsg::BlueprintActivationCommand(cmd) => activated = Some(cmd),
            _ => {}
        }
    }
    let cmd = activated.expect("activation command");
    assert!(cmd.make_active && cmd.make_default);
    assert_eq!(Some(cmd.blueprint_id), blueprint_store);
    assert!(
        blueprint_entities.iter().any(|e| e.ends_with("/EyeControls3D")),
        "{blueprint_entities:?}"
    );
    assert!(blueprint_entities.iter().any(|e| e.contains("viewport")));
    assert!(
        blueprint_entities.iter().any(|e| e.contains("time_panel")),
        "{blueprint_entities:?}"
    );
}
