//! Compare mode's controls: the compare switch with a check box per controller, which vehicle
//! the gains panel edits, the view's legend and click-to-focus.

use super::Widgets;
use super::view::ViewState;
use crate::control::ControllerKind;
use crate::interactive::Session;
use eframe::egui::{self, Color32, RichText};

/// A controller's colour for egui.
pub fn colour32(kind: ControllerKind) -> Color32 {
    let [r, g, b] = kind.colour_rgb();
    Color32::from_rgb(r, g, b)
}

/// The label a controller goes by in the app.
pub fn label(kind: ControllerKind) -> &'static str {
    match kind {
        ControllerKind::Ric => "RIC",
        ControllerKind::Fmrlc => "FMRLC",
        ControllerKind::Dflc => "direct fuzzy",
        ControllerKind::Se3 => "SE(3)",
        ControllerKind::Pid => "PID",
        ControllerKind::Custom(_) => kind.name(),
    }
}

/// The view's legend in compare mode: each controller's colour, the focused one marked,
/// a stopped one with its status (also written over the vehicle, where `vehicle_screens`
/// says it was drawn).
pub(super) fn compare_legend(
    painter: &egui::Painter,
    rect: egui::Rect,
    session: &Session,
    vehicle_screens: &[Option<egui::Pos2>],
) {
    if !session.comparing() {
        return;
    }
    let mut y = rect.top() + 10.0;
    for (i, v) in session.vehicles.iter().enumerate() {
        let c = colour32(v.kind);
        painter.rect_filled(
            egui::Rect::from_min_size(egui::pos2(rect.left() + 10.0, y), egui::vec2(14.0, 14.0)),
            2.0,
            c,
        );
        let state = if v.running() { "" } else { " (stopped)" };
        let focus = if i == session.focus {
            "  <- editing"
        } else {
            ""
        };
        painter.text(
            egui::pos2(rect.left() + 30.0, y + 7.0),
            egui::Align2::LEFT_CENTER,
            format!("{}{state}{focus}", label(v.kind)),
            egui::FontId::proportional(14.0),
            c,
        );
        y += 20.0;
    }
    // A stopped vehicle says so where it lies.
    for (v, at) in session.vehicles.iter().zip(vehicle_screens) {
        if let (false, Some(at)) = (v.running(), at) {
            painter.text(
                *at + egui::vec2(0.0, -18.0),
                egui::Align2::CENTER_BOTTOM,
                format!("{} stopped", label(v.kind)),
                egui::FontId::proportional(13.0),
                Color32::RED,
            );
        }
    }
}

/// A click in the view on a vehicle (near where `vehicle_screens` says its body was drawn)
/// focuses it.
pub(super) fn focus_by_click(
    response: &egui::Response,
    session: &mut Session,
    vehicle_screens: &[Option<egui::Pos2>],
) {
    if !session.comparing() || !response.clicked() {
        return;
    }
    let Some(pos) = response.interact_pointer_pos() else {
        return;
    };
    let hit = vehicle_screens
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.map(|p| (i, p.distance(pos))))
        .filter(|(_, d)| *d < 30.0)
        .min_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((i, _)) = hit {
        session.focus_on(i);
        session.message = format!("editing {}", label(session.focused().kind));
    }
}

/// The controller choice: one controller (radio buttons, switched without a jump), or
/// compare mode (a check box per controller, and which vehicle is edited).
pub(super) fn controller_choice(
    ui: &mut egui::Ui,
    session: &mut Session,
    view: &mut ViewState,
    widgets: &mut Widgets,
) {
    let mut comparing = session.comparing();
    let r = ui
        .checkbox(&mut comparing, "compare")
        .on_hover_text("fly several controllers side by side, each its own vehicle, in the same world (same disturbances, target, pick and place)");
    widgets.insert("compare/on".into(), r.rect);
    if r.changed() {
        if comparing {
            // Lanes sideways on the screen as it is now, every lane framed.
            view.visuals.lane_axis = super::scene::lane_axis_of(&view.camera);
            view.frame_pending = true;
        }
        let kinds: Vec<ControllerKind> = if comparing {
            ControllerKind::all()
        } else {
            vec![session.focused().kind]
        };
        if let Err(e) = session.set_compare(&kinds) {
            session.message = e;
        }
    }
    if !session.comparing() {
        let mut kind = session.focused().kind;
        ui.horizontal_wrapped(|ui| {
            for k in ControllerKind::all() {
                let r = ui.radio_value(&mut kind, k, label(k));
                widgets.insert(format!("controller/{}", k.name()), r.rect);
            }
        });
        if kind != session.focused().kind {
            session.switch_controller(kind);
        }
        return;
    }
    let flying: Vec<ControllerKind> = session.vehicles.iter().map(|v| v.kind).collect();
    ui.horizontal_wrapped(|ui| {
        for k in ControllerKind::all() {
            let mut on = flying.contains(&k);
            let r = ui.checkbox(&mut on, RichText::new(label(k)).color(colour32(k)));
            widgets.insert(format!("compare/{}", k.name()), r.rect);
            if r.changed() {
                let kinds: Vec<ControllerKind> = ControllerKind::all()
                    .into_iter()
                    .filter(|x| if *x == k { on } else { flying.contains(x) })
                    .collect();
                if let Err(e) = session.set_compare(&kinds) {
                    session.message = e;
                }
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label("editing");
        let mut focus = session.focus;
        for (i, v) in session.vehicles.iter().enumerate() {
            let r = ui.radio_value(
                &mut focus,
                i,
                RichText::new(label(v.kind)).color(colour32(v.kind)),
            );
            widgets
                .insert(format!("focus/{}", v.kind.name()), r.rect);
        }
        if focus != session.focus {
            session.focus_on(focus);
        }
    })
    .response
    .on_hover_text("the gains below and the inspector edit this vehicle's controller; click a vehicle in the view to choose it");
    ui.horizontal_wrapped(|ui| {
        ui.label("draw");
        let lanes = ui
            .radio_value(&mut view.visuals.lanes, true, "in lanes")
            .on_hover_text("each vehicle's world drawn beside the others, 0.8 m apart sideways (the physics and the target are the same in every lane)");
        widgets.insert("compare/lanes".into(), lanes.rect);
        let overlaid = ui
            .radio_value(&mut view.visuals.lanes, false, "overlaid")
            .on_hover_text("every vehicle where it flies, on top of each other");
        widgets.insert("compare/overlaid".into(), overlaid.rect);
    });
}
