#pragma once
// The rollout workers of `train`: `--jobs` processes started once for the whole run, each given
// one episode directory at a time over a socket (its fd 3) and answering when the episode's
// transitions are written. A process per episode had paid libtorch's start (about 0.5 s, as much
// as a round's simulation) and the pack's network load every round.
#include <sys/types.h>

#include "core/process.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace crossroads::qnet {

class RolloutWorkers {
public:
    // Starts `count` workers: `program --worker-channel 3`, with one BLAS thread and
    // CROSSROADS_QUIET; each one's stderr goes to a log without a name (core/process.hpp).
    RolloutWorkers(const std::filesystem::path& program, int count);
    // Closes the channels (a worker ends when its channel does) and waits for every worker; when
    // unwinding from an error, kills them first.
    ~RolloutWorkers();
    RolloutWorkers(const RolloutWorkers&) = delete;
    RolloutWorkers& operator=(const RolloutWorkers&) = delete;

    // Hands worker `i` the episode in `dir` (episode.json; the policy is dir/../policy.pt).
    void start(size_t i, const std::filesystem::path& dir);
    // Waits until worker `i` has finished its episode; throws Error with the worker's exit code
    // (input, usage, SUMO) and the end of its log when it failed or died.
    void finish(size_t i);

private:
    void start_worker(const std::filesystem::path& program, const std::vector<std::string>& env);
    // Closes the channels and waits for every worker, killing them first when `kill`.
    void stop(bool kill);
    [[noreturn]] void fail(size_t i, const std::string& what, int code);

    std::vector<std::unique_ptr<UnnamedFile>> m_logs;
    std::vector<pid_t> m_pids;
    std::vector<int> m_channels;
};

// The worker's side (train --worker-channel FD): runs each episode directory read from `fd` with
// run_worker and answers "ok" or "fail CODE"; returns when the channel closes.
void serve_rollouts(int fd);

}  // namespace crossroads::qnet
