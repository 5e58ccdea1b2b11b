//! The CLI's errors: what kind each is (its exit code) and how it reads as JSON.

use std::process::ExitCode;

use serde_json::{Value, json};

/// A user error (bad input, exit code 1) as opposed to an internal one (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UserError(pub String);

/// The result is complete but the design does not hold: no motor fits, a check fails (exit
/// code 3).
#[derive(Debug, thiserror::Error)]
#[error("the design does not fit: {0}")]
pub struct DoesNotFit(pub String);

/// 3 when the design does not fit, 1 for errors in the user's input (files, arguments,
/// physics the input leads to), 2 for anything else.
pub fn exit_code_for(err: &anyhow::Error) -> ExitCode {
    ExitCode::from(exit_status(err))
}

fn exit_status(err: &anyhow::Error) -> u8 {
    if err.is::<DoesNotFit>() {
        return 3;
    }
    let user = err.chain().any(|e| {
        e.is::<UserError>()
            || e.is::<modyn::input::LoadError>()
            || e.is::<modyn::input::InputError>()
            || e.is::<modyn::sim::vehicle::SimError>()
            || e.is::<modyn::sim::chain::ChainSimError>()
            || e.is::<modyn::dynamics::vehicle::Singular>()
            || e.is::<modyn::io::OutputError>()
            || e.is::<modyn::motion::inverse::InverseError>()
            || e.is::<modyn::symbolic::SymbolicError>()
            || e.is::<modyn::sizing::traction::MissingTable>()
            || e.is::<modyn::design::arrangement::ArrangementError>()
            // the report's other failures are the built-in models' (bugs); its output is the user's
            || e.downcast_ref::<modyn::report::vehicle::ReportError>()
                .is_some_and(|r| matches!(r, modyn::report::vehicle::ReportError::Output(_)))
    });
    if user { 1 } else { 2 }
}

/// The error as one JSON object (fix 9): `error` (the whole message), `exit_code`, and for a
/// file's content `file`, `line`, `column`, `key`, `value`, `expected`.
pub fn error_json(err: &anyhow::Error) -> Value {
    let mut doc = json!({ "error": format!("{err:#}"), "exit_code": exit_status(err) });
    let input = err.chain().find_map(|e| {
        e.downcast_ref::<modyn::input::InputError>().or_else(|| match e.downcast_ref::<modyn::input::LoadError>() {
            Some(modyn::input::LoadError::Invalid(i)) => Some(i),
            _ => None,
        })
    });
    if let Some(modyn::input::LoadError::Read { path, source }) =
        err.chain().find_map(|e| e.downcast_ref::<modyn::input::LoadError>())
    {
        doc["file"] = json!(path.display().to_string());
        doc["expected"] = json!(format!("a readable file ({source})"));
    }
    if let Some(i) = input {
        doc["file"] = json!(i.location.file.display().to_string());
        doc["line"] = json!(i.location.line);
        doc["column"] = json!(i.location.column);
        doc["key"] = json!(i.key);
        doc["value"] = json!(i.value);
        doc["expected"] = json!(i.message);
    }
    doc
}

/// The exit code of a finished run, after printing its error (as JSON if `json`).
pub fn exit_code(result: anyhow::Result<()>, json: bool) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            if json {
                eprintln!("{}", error_json(&err));
            } else {
                eprintln!("error: {err:#}");
            }
            exit_code_for(&err)
        }
    }
}
