#pragma once
// Interrupted runs leave nothing behind: SIGINT, SIGTERM and SIGHUP are handed by a minimal
// handler (one write to a pipe) to one watcher thread (so the cleanup may use any call), which kills the child
// processes still running, removes the partial outputs registered here and exits with
// 128 + the signal (130 for SIGINT, 143 for SIGTERM). A run killed by SIGKILL cannot clean up;
// the next run over the same output removes what it left (OutputClaim in core/output.hpp).
#include <sys/types.h>
#include <filesystem>
#include <functional>

namespace crossroads {

// Called first thing in a command's main, before the command starts threads of its own (they
// inherit the signals blocked; the watcher takes them). Also catches a signal that the shell
// left ignored (a background job's SIGINT). Without it the default dispositions stay and a
// later run cleans up instead.
void handle_interrupts();

// Partial outputs (staging directories, temporary files): removed if the run is interrupted
// while they are registered.
void remove_on_interrupt(const std::filesystem::path& path);
void keep_on_interrupt(const std::filesystem::path& path);

// Runs `step` with the watcher held off, so that an interrupt comes before it or after it,
// never in the middle (the renames that put an output in place).
void uninterrupted(const std::function<void()>& step);

// Child processes (each the leader of its own process group) killed, group and all, if the run
// is interrupted. spawn_process (core/process.hpp) registers them.
void kill_on_interrupt(pid_t pid);
void forget_child(pid_t pid);

}  // namespace crossroads
