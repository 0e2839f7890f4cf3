//! The left panel: simulation controls (play, step, reset, time scale, the paper scenario),
//! the end-effector target, the payload, the Disturbances section, files and view.
// Drawing only: the platform's trigonometry is fine here (clippy.toml keeps it out of the core).
#![allow(clippy::disallowed_methods)]

use super::*;

impl QmsApp {
    /// The paper's scenario from its start, playing, on the focused vehicle's controller.
    pub fn run_paper_scenario(&mut self) {
        let s = &mut self.session;
        let (kind, clock) = (s.focused().kind, s.clock);
        *s = Session::new(Scenario::paper());
        s.clock = clock;
        s.switch_controller(kind);
        s.playing = true;
    }

    /// The left panel, a section at a time, each handed what it shows and changes; the
    /// buttons that need the whole app (the paper scenario, the files) done here.
    pub(super) fn controls(&mut self, ui: &mut egui::Ui) {
        if simulation_section(ui, &mut self.session, &mut self.widgets) {
            self.run_paper_scenario();
        }
        ui.separator();
        target_section(ui, &mut self.session, &mut self.widgets);
        ui.separator();
        payload_section(ui, &mut self.session, &mut self.widgets);
        ui.separator();
        let header = egui::CollapsingHeader::new(RichText::new("Disturbances").heading())
            .id_salt("disturbances")
            .show(ui, |ui| {
                self.disturbances_panel
                    .ui(ui, &mut self.session, &mut self.widgets)
            });
        self.widgets
            .insert("disturbance/header".into(), header.header_response.rect);
        ui.separator();
        windows_section(
            ui,
            &mut self.robustness,
            &mut self.identification.open,
            &mut self.widgets,
        );
        ui.separator();
        match files_section(ui, &mut self.paths, &mut self.widgets) {
            Some(FileAction::Open) => self.open_scenario_dialog(),
            Some(FileAction::Load) => self.load_scenario(),
            Some(FileAction::SaveAs) => self.save_as(false),
            Some(FileAction::Save) => self.save_scenario(),
            Some(FileAction::ExportAs) => self.save_as(true),
            Some(FileAction::Export) => self.export_csv(),
            None => {}
        }
        ui.separator();
        view_section(ui, &mut self.view, &mut self.widgets);
    }
}

/// What a button of the Files section asks the app for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FileAction {
    /// Choose a scenario file and load it.
    Open,
    /// Load the scenario file named.
    Load,
    /// Save the scenario, choosing where.
    SaveAs,
    /// Save the scenario to the file named.
    Save,
    /// Export the plot window's samples as CSV, choosing where.
    ExportAs,
    /// Export them to the CSV file named.
    Export,
}

/// Play, step, reset, the time scale; whether "run the paper scenario" was pressed.
fn simulation_section(ui: &mut egui::Ui, s: &mut Session, widgets: &mut Widgets) -> bool {
    ui.heading("Simulation");
    ui.horizontal(|ui| {
        if ui
            .button(if s.playing { "pause" } else { "play" })
            .clicked()
        {
            s.playing = !s.playing;
        }
        if ui.button("step").on_hover_text("one plant step (1 ms), then paused").clicked() {
            s.playing = false;
            s.step_once();
        }
        if ui
            .button("reset")
            .on_hover_text("back to the scenario's start, keeping the controllers and gains (a new recording starts)")
            .clicked()
        {
            s.reset();
        }
    });
    ui.add(
        egui::Slider::new(&mut s.time_scale, 0.1..=10.0)
            .logarithmic(true)
            .text("time scale"),
    )
    .on_hover_text(
        "simulated seconds per real second, 0.1 to 10 (the physics is the same at any scale)",
    );
    let paper = ui.button("run the paper scenario").on_hover_text(
        "the built-in scenario of the paper's section 6: pick 150 g at 15 s, place at 65 s, 100 s",
    );
    widgets.insert("button/paper".into(), paper.rect);
    paper.clicked()
}

/// The end effector's target: its position and the gripper's angles, the move's duration,
/// whether it is reachable, "fly there".
fn target_section(ui: &mut egui::Ui, s: &mut Session, widgets: &mut Widgets) {
    ui.heading("Target (end effector)");
    let mut pos = s.target.position_m;
    let mut rpy = s.target.gripper_rpy_rad;
    let mut changed = false;
    ui.horizontal(|ui| {
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            let label = ui.label(*name);
            let field = ui
                .add(
                    egui::DragValue::new(&mut pos[k])
                        .speed(0.01)
                        .suffix(" m")
                        .custom_formatter(super::format::widget_text),
                )
                .labelled_by(label.id);
            widgets.insert(format!("target/{name}"), field.rect);
            changed |= field.changed();
        }
    });
    for (k, name) in ["gripper roll", "gripper pitch", "gripper yaw"]
        .iter()
        .enumerate()
    {
        let range = if k == 2 {
            -std::f64::consts::PI..=std::f64::consts::PI
        } else {
            -std::f64::consts::FRAC_PI_2..=std::f64::consts::FRAC_PI_2
        };
        changed |= ui
            .add(
                egui::Slider::new(&mut rpy[k], range)
                    .text(format!("{name} (rad)"))
                    .custom_formatter(super::format::widget_text),
            )
            .changed();
    }
    if changed {
        s.preview_target(pos, rpy);
    }
    ui.add(egui::Slider::new(&mut s.move_duration_s, 0.5..=30.0).text("move duration (s)"))
        .on_hover_text(
            "how long a move to a new target takes: a quintic (rest to rest), s, 0.5 to 30",
        );
    match &s.target.problem {
        None => {
            ui.label(RichText::new("reachable").color(Color32::from_rgb(20, 140, 60)));
        }
        Some(p) => {
            ui.label(RichText::new(format!("unreachable: {p}")).color(Color32::RED));
        }
    }
    if ui
        .button("fly there")
        .on_hover_text("fly the end effector to the target above (refused when unreachable)")
        .clicked()
    {
        let _ = s.commit_target();
    }
    ui.label("Drag the green marker in the view (hold Shift to move it vertically).");
}

/// The payload: carried or resting, its mass, the pick tolerance, pick and place.
fn payload_section(ui: &mut egui::Ui, s: &mut Session, widgets: &mut Widgets) {
    ui.heading("Payload");
    ui.label(format!(
        "{} ({:.3} kg), gripper {:.3} m away",
        if s.focused().payload.carried {
            "carried"
        } else {
            "resting"
        },
        s.focused().payload.mass_kg,
        s.focused().gripper_to_payload_m()
    ));
    if !s.focused().payload.carried {
        let mut mass = s.focused().payload.mass_kg;
        let r = ui
            .add(egui::Slider::new(&mut mass, 0.01..=0.5).text("mass (kg)"))
            .on_hover_text("the resting payload's mass, kg, in [0.01, 0.5] (every vehicle's in compare mode); the controller does not know it");
        if r.changed()
            && let Err(e) = s.set_payload_mass(mass)
        {
            s.message = e;
        }
    }
    ui.add(egui::Slider::new(&mut s.pick_tolerance_m, 0.01..=0.3).text("pick tolerance (m)"))
        .on_hover_text("a pick needs the gripper this close to the payload, m, 0.01 to 0.3");
    ui.horizontal(|ui| {
        let pick = ui.button("pick (P)").on_hover_text(
            "attach the payload if the gripper is within the tolerance (momentum conserved)",
        );
        if pick.clicked() {
            let _ = s.pick();
        }
        let place = ui
            .button("place (L)")
            .on_hover_text("release the payload where the gripper is");
        if place.clicked() {
            let _ = s.place();
        }
        widgets.insert("button/pick".into(), pick.rect);
        widgets.insert("button/place".into(), place.rect);
    });
}

/// The buttons that open the Robustness and Identification windows, and the sweep's progress.
fn windows_section(
    ui: &mut egui::Ui,
    robustness: &mut robustness::RobustnessPanel,
    identification_open: &mut bool,
    widgets: &mut Widgets,
) {
    ui.heading("Robustness");
    let r = window_toggle(
        ui,
        &mut robustness.open,
        ["robustness sweep...", "hide the robustness sweep"],
        "run this scenario many times over a range of payload mass, wind, delay or a rotor's effectiveness, per controller, in the background; see success rate and error",
    );
    widgets.insert("button/robustness".into(), r);
    if let Some(l) = &robustness.live
        && l.running()
    {
        let (done, total) = l.progress();
        ui.label(format!("sweeping: {done} / {total} runs"));
    }
    let r = window_toggle(
        ui,
        identification_open,
        ["rotor identification...", "hide the identification"],
        "the paper's section 4: a rotor on a virtual test stand, KF and KM fitted with their 95% intervals, or your own stand's CSV; apply them to the controller's mixer",
    );
    widgets.insert("button/identification".into(), r);
}

/// The scenario and CSV files' paths and their buttons; the action asked for.
fn files_section(
    ui: &mut egui::Ui,
    paths: &mut files::Paths,
    widgets: &mut Widgets,
) -> Option<FileAction> {
    let mut action = None;
    ui.heading("Files");
    ui.horizontal(|ui| {
        let label = ui.label("scenario file");
        ui.text_edit_singleline(&mut paths.scenario)
            .labelled_by(label.id);
    });
    ui.horizontal(|ui| {
        let open = ui.button("open…").on_hover_text("choose a scenario file");
        widgets.insert("button/open".into(), open.rect);
        if open.clicked() {
            action = Some(FileAction::Open);
        }
        if ui
            .button("load")
            .on_hover_text("load the file named above")
            .clicked()
        {
            action = Some(FileAction::Load);
        }
        if ui
            .button("save as…")
            .on_hover_text("save the scenario with the gains in use, choosing where")
            .clicked()
        {
            action = Some(FileAction::SaveAs);
        }
        if ui
            .button("save")
            .on_hover_text("save to the file named above")
            .clicked()
        {
            action = Some(FileAction::Save);
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label("CSV file");
        ui.text_edit_singleline(&mut paths.export)
            .labelled_by(label.id);
    });
    ui.horizontal(|ui| {
        if ui
            .button("export recorded run (CSV)…")
            .on_hover_text("the plot window's samples as CSV, choosing where")
            .clicked()
        {
            action = Some(FileAction::ExportAs);
        }
        let export = ui.button("export").on_hover_text("to the file named above");
        widgets.insert("button/export".into(), export.rect);
        if export.clicked() {
            action = Some(FileAction::Export);
        }
    });
    action
}

/// The camera: follow the vehicle, frame it, reset the view.
fn view_section(ui: &mut egui::Ui, view: &mut view::ViewState, widgets: &mut Widgets) {
    ui.heading("View");
    ui.checkbox(&mut view.follow, "follow the vehicle")
        .on_hover_text("the camera keeps looking at the vehicle as it flies");
    ui.horizontal(|ui| {
        let frame = ui
            .button("frame the vehicle")
            .on_hover_text("look at the vehicle and the payload from where both fit the view (F)");
        widgets.insert("button/frame".into(), frame.rect);
        if frame.clicked() {
            view.frame_pending = true;
        }
        if ui
            .button("reset view")
            .on_hover_text("the default camera over the whole grid")
            .clicked()
        {
            view.camera = OrbitCamera::default();
        }
    });
}

/// A button that opens a window (`labels[0]`) or hides it (`labels[1]`); its rectangle.
fn window_toggle(ui: &mut egui::Ui, open: &mut bool, labels: [&str; 2], help: &str) -> egui::Rect {
    let r = ui.button(labels[usize::from(*open)]).on_hover_text(help);
    if r.clicked() {
        *open = !*open;
    }
    r.rect
}
