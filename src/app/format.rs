//! Numbers as the panels print them: fixed decimals, and a value that rounds to zero printed
//! as zero ("0.00", never "-0.00": a sign on nothing reads as a direction).

/// `v` with `digits` decimals; `-0.00` (a small negative value, or -0) becomes `0.00`.
pub fn fixed(v: f64, digits: usize) -> String {
    unsigned_zero(format!("{v:.digits$}"))
}

/// A drag value's or a slider's text ([`eframe::egui::emath::format_with_decimals_in_range`], egui's
/// own) without the sign of a value that shows as zero.
pub fn widget_text(v: f64, decimals: std::ops::RangeInclusive<usize>) -> String {
    unsigned_zero(eframe::egui::emath::format_with_decimals_in_range(
        v, decimals,
    ))
}

/// `x` rounded to a whole number with thousands separators: "1,240" for 1240.4 (negative
/// values print as 0).
pub fn whole(x: f64) -> String {
    let digits = format!("{:.0}", x.max(0.0));
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

fn unsigned_zero(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_owned(),
        _ => s,
    }
}

#[cfg(test)]
mod tests {
    use super::{fixed, whole, widget_text};

    #[test]
    fn a_value_that_rounds_to_zero_has_no_sign() {
        assert_eq!(fixed(-0.0, 2), "0.00");
        assert_eq!(fixed(-0.004, 2), "0.00");
        assert_eq!(fixed(-0.0004, 0), "0");
        assert_eq!(fixed(0.004, 2), "0.00");
        // Anything that shows a digit keeps its sign.
        assert_eq!(fixed(-0.006, 2), "-0.01");
        assert_eq!(fixed(-12.5, 1), "-12.5");
        assert_eq!(fixed(1.23456, 3), "1.235");
        assert_eq!(fixed(f64::NAN, 2), "NaN");
        assert_eq!(fixed(f64::NEG_INFINITY, 2), "-inf");
        // The widgets' text: egui's, unsigned at zero.
        assert_eq!(widget_text(-0.0001, 2..=2), "0.00");
        assert_eq!(widget_text(-0.25, 2..=2), "-0.25");
    }

    #[test]
    fn whole_numbers_have_thousands_separators() {
        assert_eq!(whole(0.0), "0");
        assert_eq!(whole(-3.0), "0");
        assert_eq!(whole(999.4), "999");
        assert_eq!(whole(1240.4), "1,240");
        assert_eq!(whole(3600.0), "3,600");
        assert_eq!(whole(1_234_567.0), "1,234,567");
    }
}
