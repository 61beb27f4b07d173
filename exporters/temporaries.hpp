#pragma once
// The temporaries of AtomicFile (atomic_file.hpp) that exist right now, so that a run stopped
// by SIGINT, SIGTERM or SIGHUP (Ctrl-C, a timeout) removes them before it dies: otherwise
// the outputs' `<name>.tmp-<pid>-<n>` files, opened before the simulation starts, stay behind.
// The handler only unlinks and re-raises (both async-signal-safe); the slots it reads are
// plain character arrays behind an atomic flag.
#include <filesystem>

namespace labansim::exporters {

/// Registers `path` for removal on a fatal signal; returns its slot, or -1 when every slot is
/// taken or the path is too long (the file is then only removed by its AtomicFile).
int register_temporary(const std::filesystem::path& path);
/// Forgets a slot (after a commit's rename or a removal).
void forget_temporary(int slot);

}  // namespace labansim::exporters
