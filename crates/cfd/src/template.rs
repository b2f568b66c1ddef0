//! The dictionaries live in `templates/` as data, with `{{name}}`
//! placeholders; [`render`] fills them and refuses a placeholder it has no
//! value for (so a template and its writer cannot drift apart silently).

use crate::error::CfdError;

/// Fills every `{{key}}` of `template` from `values`.
pub fn render(name: &str, template: &str, values: &[(&str, String)]) -> Result<String, CfdError> {
    let mut out = String::with_capacity(template.len() + 256);
    let mut rest = template;
    while let Some(i) = rest.find("{{") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 2..];
        let j = after.find("}}").ok_or_else(|| CfdError::Template {
            template: name.into(),
            what: "an unclosed {{".into(),
        })?;
        let key = &after[..j];
        let v = values
            .iter()
            .find(|(k, _)| *k == key)
            .ok_or_else(|| CfdError::Template {
                template: name.into(),
                what: format!("no value for {{{{{key}}}}}"),
            })?;
        out.push_str(&v.1);
        rest = &after[j + 2..];
    }
    out.push_str(rest);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_and_refuses_missing() {
        let s = render(
            "t",
            "a {{x}} b {{y}}",
            &[("x", "1".into()), ("y", "2".into())],
        )
        .unwrap();
        assert_eq!(s, "a 1 b 2");
        assert!(render("t", "a {{z}}", &[("x", "1".into())]).is_err());
        assert!(render("t", "a {{z", &[]).is_err());
    }
}
