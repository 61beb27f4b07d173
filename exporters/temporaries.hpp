#pragma once
// The temporaries of AtomicFile (atomic_file.hpp) that exist right now, so that a run stopped
// by SIGINT, SIGTERM or SIGHUP (Ctrl-C, a timeout) removes them before it dies: otherwise
// the outputs' `<name>.tmp-<pid>-<n>` files, opened before the simulation starts, stay behind.
// The handler only unlinks and re-raises (both async-signal-safe); the slots it reads are
// plain character arrays behind an atomic flag.
#include <cstddef>
#include <filesystem>

namespace labansim::exporters {

/// Registers `path` for removal on a fatal signal; returns its slot, or -1 when every slot is
/// taken or the path is too long (the file is then only removed by its AtomicFile).
int register_temporary(const std::filesystem::path& path);
/// Forgets a slot (after a commit's rename or a removal).
void forget_temporary(int slot);

/// Registers the output folder this run created, and `levels` (1: the folder alone) folders
/// made for it up its path: after the temporaries, a fatal signal (or remove_temporaries_now)
/// removes each if it is empty. One at a time.
void register_created_folder(const std::filesystem::path& path, int levels = 1);
/// Forgets the folder (the run committed its outputs, or removed the folder itself).
void forget_created_folder();

/// Unlinks every registered temporary and removes the registered folder if empty; only
/// async-signal-safe calls, for the signal handler and for a terminate handler.
void remove_temporaries_now();

/// Removes the temporaries in `dir` (`<name>.tmp-<pid>-<n>`, regular files) left by processes
/// that no longer exist (a SIGKILL, a power cut); returns how many. Choice (docs/outputs.md):
/// a pid with no process (kill(pid, 0) fails with ESRCH) is dead; a live pid, or one this user
/// may not signal, keeps its files.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace labansim::exporters
