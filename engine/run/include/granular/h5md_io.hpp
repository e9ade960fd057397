#pragma once
// H5MD 1.1 layout of particles: /particles/<set>/{box, position, velocity,
// angular_velocity, image}, each element {step, time, value} with value
// frames x N x 3. See docs/FORMAT.md.
#include <string>
#include <vector>

#include "granular/h5.hpp"
#include "granular/scene.hpp"
#include "granular/world.hpp"

namespace granular {

// One time-dependent H5MD element: `values` holds frames x N x 3 numbers.
template <class T>
void write_element(const h5::File& f, const std::string& group, const std::vector<double>& times,
                   const std::vector<T>& values, std::size_t particles, bool compress = false);

// /particles/<set>/box: @dimension, @boundary, and edges as a time-dependent
// element whose value is frames x 3 x 3, the box vectors as rows (H5MD's
// general form; MDAnalysis reads no other).
void write_box_attributes(const h5::File& f, const std::string& set, const Scene& scene);
std::vector<double> box_edges(const Scene& scene);  // one frame: 3 x 3, row-major
void write_box(const h5::File& f, const std::string& set, const Scene& scene, const std::vector<double>& times);

// Grain and wall state at time T (every particle moved there), one frame.
void write_state_frame(const h5::File& f, const Scene& scene, const State& s, double T, double time_value);

// The world initialise wrote: grains and walls at time 0. Refuses a file made
// for another scene (count, box, walls, diameter).
World read_initial_world(const Scene& scene, const h5::File& f);

}  // namespace granular
