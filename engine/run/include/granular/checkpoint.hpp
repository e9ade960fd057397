#pragma once
// A checkpoint is the whole state of a run, exactly: particles with their
// local times, the neighbourhoods (the lists follow from them), every pending event, the
// collision log and the recorder. Taking one changes nothing, so a resumed
// run ends bit-identical to an uninterrupted one.
#include <string>

#include "granular/engine.hpp"
#include "granular/h5.hpp"
#include "granular/recorder.hpp"

namespace granular {

// Everything but the engine's template-specific part.
void save_state(const h5::File& f, const State& s);
void load_state(const h5::File& f, State& s);
void save_log(const h5::File& f, const CollisionLog& log, const EngineStats& stats);
void load_log(const h5::File& f, CollisionLog& log, EngineStats& stats);
void save_neighbourhoods(const h5::File& f, const Neighbourhoods& near);
void load_neighbourhoods(const h5::File& f, Eigen::Matrix3Xd& centre, Eigen::VectorXd& reach);
void save_events(const h5::File& f, const std::vector<Event>& events);
std::vector<Event> load_events(const h5::File& f);

// A checkpoint being written is CHECKPOINT + this + the writer's pid.
inline constexpr const char* kCheckpointWriting = ".writing-";

// Writes atomically (temporary name, then rename). Throws OutputError (the
// previous checkpoint intact) when the file cannot be written.
template <class Rule, bool kSliding>
void save_checkpoint(const std::string& path, const std::string& scene_json, const Engine<Rule, kSliding>& engine,
                     const Recorder& recorder, double cpu_seconds);

// Returns the CPU seconds spent before the checkpoint. Throws InputError if
// the checkpoint belongs to another scene.
template <class Rule, bool kSliding>
double load_checkpoint(const std::string& path, const std::string& scene_json, Engine<Rule, kSliding>& engine,
                       State& state, Recorder& recorder);

}  // namespace granular

#include "granular/checkpoint_impl.hpp"
