//! `preshape`: the command line of the preshape project. Errors go to stderr with a non-zero
//! exit code and name the field or flag at fault.

mod cli;

fn main() -> std::process::ExitCode {
    if let Some(missing) = missing_cpu_features() {
        eprintln!(
            "error: this preshape was built for x86-64-v3 CPUs (.cargo/config.toml) and this CPU \
             lacks {missing}; rebuild with RUSTFLAGS=\"-C target-cpu=x86-64\" cargo build --release"
        );
        return std::process::ExitCode::from(1);
    }
    cli::main()
}

/// The instruction-set extensions this build was compiled for that the CPU does not have
/// (running on would end in an illegal instruction somewhere in the simulator).
fn missing_cpu_features() -> Option<String> {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
    {
        let missing: Vec<&str> = [
            ("avx2", std::arch::is_x86_feature_detected!("avx2")),
            ("fma", std::arch::is_x86_feature_detected!("fma")),
            ("bmi2", std::arch::is_x86_feature_detected!("bmi2")),
        ]
        .into_iter()
        .filter(|(_, present)| !present)
        .map(|(name, _)| name)
        .collect();
        if !missing.is_empty() {
            return Some(missing.join(", "));
        }
    }
    None
}
