//! The `modyn` command: a thin layer over the library (see `modyn --help`; exit codes in
//! `cli`'s module doc).

use std::process::ExitCode;

use clap::Parser;

mod cli;

fn main() -> ExitCode {
    // usage errors are bad input like any other: exit code 1 (help and version: 0)
    let args = match cli::Args::try_parse() {
        Ok(args) => args,
        Err(e) if e.use_stderr() && cli::asks_for_json(std::env::args()) => {
            // a usage error under --format json is JSON too
            eprintln!("{}", serde_json::json!({ "error": e.to_string().trim(), "exit_code": 1 }));
            return ExitCode::from(1);
        }
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 1 } else { 0 });
        }
    };
    let json = args.command.wants_json();
    cli::exit_code(cli::run(args), json)
}
