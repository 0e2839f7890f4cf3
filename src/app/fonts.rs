//! The app's fonts: egui's Ubuntu-Light for all text, proportional and monospace, with egui's
//! own icon font as the fallback. egui's default set adds Hack for monospace, 309 KB of the
//! web bundle for the few numbers the Identification window lines up; Ubuntu-Light's digits
//! are all one width, so those columns still line up.

use eframe::egui::{self, FontData, FontDefinitions, FontFamily};
use std::sync::Arc;

/// The font of every text.
const TEXT: &str = "Ubuntu-Light";
/// egui's icons (`egui::special_emojis`), which no text font has.
const ICONS: &str = "egui-icons";

/// The app's font definitions: both families are the text font, then the icons.
pub fn definitions() -> FontDefinitions {
    let mut defs = FontDefinitions::empty();
    defs.font_data.insert(
        TEXT.to_owned(),
        Arc::new(FontData::from_static(epaint_default_fonts::UBUNTU_LIGHT)),
    );
    // As egui scales it in its defaults.
    defs.font_data.insert(
        ICONS.to_owned(),
        Arc::new(
            FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(egui::FontTweak {
                scale: 0.90,
                ..Default::default()
            }),
        ),
    );
    for family in [FontFamily::Proportional, FontFamily::Monospace] {
        defs.families
            .insert(family, vec![TEXT.to_owned(), ICONS.to_owned()]);
    }
    defs
}

/// Installs the app's fonts in `ctx` (before its first pass: a context has none of its own).
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A context with the app's fonts in effect (they apply from the next pass).
    fn context() -> egui::Context {
        let ctx = egui::Context::default();
        install(&ctx);
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        ctx
    }

    fn width(ctx: &egui::Context, text: &str, font: egui::FontId) -> f32 {
        ctx.fonts_mut(|f| f.layout_no_wrap(text.to_owned(), font, egui::Color32::WHITE))
            .size()
            .x
    }

    #[test]
    fn one_text_font_for_both_families_and_the_glyphs_the_app_writes() {
        let defs = definitions();
        assert_eq!(defs.font_data.len(), 2, "{:?}", defs.font_data.keys());
        for family in [FontFamily::Proportional, FontFamily::Monospace] {
            assert_eq!(defs.families[&family], [TEXT, ICONS]);
        }
        let ctx = context();
        // The non-ASCII characters of the app's labels, and ones a user may type or a file
        // name may hold.
        for c in ['…', '°', '²', 'µ', '±', '×', 'é', 'ü'] {
            assert!(
                ctx.fonts_mut(|f| f.has_glyph(&egui::FontId::proportional(14.0), c)),
                "no glyph for {c:?}"
            );
        }
    }

    /// The Identification window's columns of numbers line up: every digit is as wide.
    #[test]
    fn digits_are_all_one_width() {
        let ctx = context();
        let font = egui::FontId::monospace(11.0);
        let widths: Vec<f32> = ('0'..='9')
            .map(|d| width(&ctx, &d.to_string().repeat(10), font.clone()))
            .collect();
        for w in &widths {
            assert!((w - widths[0]).abs() < 0.01, "{widths:?}");
        }
    }
}
