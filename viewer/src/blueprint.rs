//! The blueprint (viewer layout) sent with every recording.
//!
//! Rerun 0.36's Rust SDK has a blueprint builder (`rerun::blueprint`) that covers containers,
//! views, contents and panels, but its `Spatial3DView` cannot set view properties such as the
//! camera (`EyeControls3D`): the property setter is crate-private and the view id is not exposed.
//! Without a camera the 3D view frames the whole 3 km runway and the aircraft is a speck, so we:
//! 1. build the layout with the builder and capture its messages in an in-memory stream;
//! 2. find the 3D view's blueprint entity (`view/<uuid>`) in those messages;
//! 3. log an `EyeControls3D` (camera behind-left-above the CG, in the view's origin frame,
//!    which is `world/aircraft`, so it rides with the aircraft) into the *same* blueprint store
//!    (same store id) at `view/<uuid>/EyeControls3D`, which is where the viewer (and the Python
//!    SDK) keep view properties;
//! 4. send all of it, followed by the activation command, into the real recording.

use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, Horizontal, SelectionPanel, Spatial3DView, Tabs,
    TextDocumentView, TimePanel, TimeSeriesView, Vertical,
};
use rerun::external::re_log_types::BlueprintActivationCommand;
use rerun::external::re_sdk_types::blueprint::archetypes::{EyeControls3D, ViewBlueprint};
use rerun::external::re_sdk_types::blueprint::components::{Eye3DKind, ViewClass};
use rerun::log::{Chunk, LogMsg};
use rerun::{ApplicationId, RecordingStream, RecordingStreamBuilder, StoreKind};

use crate::SIM_TIME;

/// Camera of the 3D view in body axes (x fwd, y right, z down; the view's origin is
/// `world/aircraft`): behind, left of and above the CG, so it follows the aircraft.
/// (With origin `world`, a fixed camera position plus `tracking_entity = world/aircraft` still
/// left the camera at that fixed runway-frame point in a 0.36.3 headless screenshot.)
const EYE_OFFSET_M: [f32; 3] = [-50.0, -32.0, -16.0];

fn layout() -> Blueprint {
    // Origin at the aircraft: the camera below is in body axes and so follows the aircraft,
    // while the contents still include the whole world (runway).
    let scene = Spatial3DView::new("Aircraft on runway")
        .with_origin("world/aircraft")
        .with_contents(["/world/**"]);
    let mu = TimeSeriesView::new("Friction coefficient mu [-]").with_origin("friction");
    let loads = TimeSeriesView::new("Normal load per gear [N]").with_origin("gear/normal_load");
    let slip = TimeSeriesView::new("Main-wheel slip ratio [-]").with_origin("gear/slip");
    let brakes = TimeSeriesView::new("Brakes [0..1]").with_origin("brakes");
    let speed = TimeSeriesView::new("Speeds [m/s]").with_origin("speed");
    let fdr = TimeSeriesView::new("FDR inputs").with_origin("fdr");
    let runway = TextDocumentView::new("Runway").with_origin("runway_info");

    let plots = Vertical::new([
        mu.into(),
        loads.into(),
        slip.into(),
        Tabs::new([brakes.into(), speed.into(), fdr.into()]).into(),
    ]);
    let left = Vertical::new([scene.into(), runway.into()]).with_row_shares([6.0, 1.0]);

    Blueprint::new(Horizontal::new([left.into(), plots.into()]).with_column_shares([1.1, 1.0]))
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_state(PanelState::Collapsed)
                .with_timeline(SIM_TIME),
        )
}

/// Build the blueprint and send it (activated, and as the default) into `rec`.
pub(crate) fn send(rec: &RecordingStream, app_id: &ApplicationId) -> Result<(), String> {
    // 1. Capture what the builder would send.
    let (tmp, storage) = RecordingStreamBuilder::new(app_id.clone())
        .memory()
        .map_err(|e| e.to_string())?;
    layout()
        .send(
            &tmp,
            BlueprintActivation {
                make_active: true,
                make_default: true,
            },
        )
        .map_err(|e| e.to_string())?;
    let captured = storage.take();
    drop(tmp);

    let mut blueprint_msgs = Vec::new();
    let mut activation: Option<BlueprintActivationCommand> = None;
    for msg in captured {
        match msg {
            LogMsg::BlueprintActivationCommand(cmd) => activation = Some(cmd),
            msg if msg.store_id().kind() == StoreKind::Blueprint => blueprint_msgs.push(msg),
            _ => {} // the temporary recording's own store info
        }
    }
    let activation = activation.ok_or("blueprint builder sent no activation command")?;

    // 2. Find the 3D view's entity path.
    let view_class = ViewBlueprint::descriptor_class_identifier().component;
    let mut view_path = None;
    for msg in &blueprint_msgs {
        let LogMsg::ArrowMsg(_, arrow) = msg else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(arrow).map_err(|e| e.to_string())?;
        let is_3d = chunk
            .iter_component::<ViewClass>(view_class)
            .any(|classes| classes.iter().any(|c| c.0.as_str() == "3D"));
        if is_3d {
            view_path = Some(chunk.entity_path().to_string());
        }
    }
    let view_path = view_path.ok_or("blueprint has no 3D view")?;

    // 3. The camera, in the same blueprint store.
    let (bp, bp_storage) = RecordingStreamBuilder::new(app_id.clone())
        .recording_id(activation.blueprint_id.recording_id().clone())
        .blueprint()
        .memory()
        .map_err(|e| e.to_string())?;
    bp.set_time_sequence("blueprint", 0);
    bp.log(
        format!("{}/EyeControls3D", view_path.trim_start_matches('/')),
        &EyeControls3D::new()
            .with_kind(Eye3DKind::Orbital)
            .with_position(EYE_OFFSET_M)
            .with_look_target([0.0, 0.0, 0.0])
            .with_eye_up([0.0, 0.0, -1.0]),
    )
    .map_err(|e| e.to_string())?;
    let extra = bp_storage.take();
    drop(bp);
    blueprint_msgs.extend(
        extra
            .into_iter()
            .filter(|m| matches!(m, LogMsg::ArrowMsg(store, _) if *store == activation.blueprint_id)),
    );

    // 4. Into the recording, activation last.
    rec.send_blueprint(blueprint_msgs, activation);
    Ok(())
}
