//! `preshape`: the command line of the preshape project. Errors go to stderr with a non-zero
//! exit code and name the field or flag at fault.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
