#include "granular/h5md_io.hpp"

#include <cmath>

#include "granular/error.hpp"

namespace granular {

template <class T>
void write_element(const h5::File& f, const std::string& group, const std::vector<double>& times,
                   const std::vector<T>& values, std::size_t particles, bool compress) {
  const hsize_t frames = times.size();
  std::vector<std::int64_t> steps(frames);
  for (hsize_t k = 0; k < frames; ++k) steps[k] = static_cast<std::int64_t>(k);
  h5::write(f, group + "/step", steps);
  h5::write(f, group + "/time", times);
  h5::write(f, group + "/value", values, {frames, particles, 3}, compress);
}
template void write_element<double>(const h5::File&, const std::string&, const std::vector<double>&,
                                    const std::vector<double>&, std::size_t, bool);
template void write_element<float>(const h5::File&, const std::string&, const std::vector<double>&,
                                   const std::vector<float>&, std::size_t, bool);
template void write_element<std::int32_t>(const h5::File&, const std::string&, const std::vector<double>&,
                                          const std::vector<std::int32_t>&, std::size_t, bool);

void write_box_attributes(const h5::File& f, const std::string& set, const Scene& scene) {
  const std::string box = "/particles/" + set + "/box";
  h5::make_group(f, box);
  h5::write_attr(f, box, "dimension", std::int64_t{3});
  h5::write_attr(f, box, "boundary",
                 std::string(scene.couette() ? "periodic periodic none" : "periodic periodic periodic"));
  // H5MD has no sliding boundary: the slide is said beside it.
  if (scene.lees_edwards()) h5::write_attr(f, box, "lees_edwards_shear_rate", scene.imposed_shear_rate);
}

std::vector<double> box_edges(const Scene& scene) {
  return {scene.box.x(), 0, 0, 0, scene.box.y(), 0, 0, 0, scene.box.z()};
}

void write_box(const h5::File& f, const std::string& set, const Scene& scene, const std::vector<double>& times) {
  write_box_attributes(f, set, scene);
  std::vector<double> edges;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto frame = box_edges(scene);
    edges.insert(edges.end(), frame.begin(), frame.end());
  }
  write_element(f, "/particles/" + set + "/box/edges", times, edges, 3);
}

namespace {

std::vector<double> columns(const Eigen::Matrix3Xd& m, int first, int count) {
  const double* p = m.data() + 3 * first;
  return std::vector<double>(p, p + 3 * count);
}

}  // namespace

void write_state_frame(const h5::File& f, const Scene& scene, const State& s, double T, double time_value) {
  // Walls stay in their planes: only x and y wrap for them.
  const std::array<bool, 3> periodic{true, true, !scene.couette()};
  const Eigen::Vector3d box(scene.box[0], scene.box[1], scene.box[2]);
  Eigen::Matrix3Xd r(3, s.size());
  Image3 images = s.image;
  for (int i = 0; i < s.size(); ++i) {
    r.col(i) = s.position_at(i, T);
    wrap_periodic(r.col(i), images.col(i), box, periodic);
  }
  const std::vector<double> times{time_value};
  const int ng = s.grains, nw = s.walls();
  write_element(f, "/particles/grains/position", times, columns(r, 0, ng), ng);
  write_element(f, "/particles/grains/velocity", times, columns(s.v, 0, ng), ng);
  if (s.has_spin()) write_element(f, "/particles/grains/angular_velocity", times, columns(s.w, 0, ng), ng);
  const std::int32_t* img = images.data();
  write_element(f, "/particles/grains/image", times, std::vector<std::int32_t>(img, img + 3 * ng), ng);
  if (nw > 0) {
    write_element(f, "/particles/walls/position", times, columns(r, ng, nw), nw);
    write_element(f, "/particles/walls/velocity", times, columns(s.v, ng, nw), nw);
  }
  write_box(f, "grains", scene, times);
  write_box(f, "walls", scene, times);
  h5::write_attr(f, "/particles/grains", "diameter", scene.diameter);
}

World read_initial_world(const Scene& scene, const h5::File& f) {
  World world = make_world(scene);
  State& s = world.state;
  const int ng = scene.count;
  // One frame of n x 3 values, its shape checked before it is read.
  auto frame = [&](const std::string& path, int n, const std::string& what) {
    const h5::Dims dims = h5::shape(f, path);
    if (dims.size() != 3 || dims[0] != 1 || dims[1] != static_cast<hsize_t>(n) || dims[2] != 3)
      throw InputError(f.path() + ": " + path + ": expected 1 x " + std::to_string(n) + " x 3 for " + what +
                       "; expected a file made for this scene");
    return h5::read<double>(f, path);
  };
  auto r = frame("/particles/grains/position/value", ng, "the scene's /grains/count");
  const double d = h5::read_attr_double(f, "/particles/grains", "diameter");
  if (!(std::abs(d - scene.diameter) <= 1e-12 * scene.diameter))
    throw InputError(f.path() + ": /particles/grains@diameter: " + std::to_string(d) + " differs from the scene's " +
                     std::to_string(scene.diameter) +
                     " (another box or solid fraction); expected a file made for this scene");
  auto v = frame("/particles/grains/velocity/value", ng, "the scene's /grains/count");
  const std::string image = "/particles/grains/image/value";
  const h5::Dims image_dims = h5::shape(f, image);
  if (image_dims != h5::Dims{1, static_cast<hsize_t>(ng), 3})
    throw InputError(f.path() + ": " + image + ": expected 1 x " + std::to_string(ng) +
                     " x 3 for the scene's /grains/count; expected a file made for this scene");
  auto img = h5::read<std::int32_t>(f, image);
  for (std::size_t k = 0; k < 3 * static_cast<std::size_t>(ng); ++k) {
    if (!std::isfinite(r[k]) || !std::isfinite(v[k]))
      throw InputError(f.path() + ": /particles/grains/" + (std::isfinite(r[k]) ? "velocity" : "position") +
                       "/value: grain " + std::to_string(k / 3) + " is not finite; expected finite numbers");
    s.r.data()[k] = r[k];
    s.v.data()[k] = v[k];
    s.image.data()[k] = img[k];
  }
  if (s.has_spin() && f.exists("/particles/grains/angular_velocity/value")) {
    auto w = frame("/particles/grains/angular_velocity/value", ng, "the scene's /grains/count");
    for (std::size_t k = 0; k < w.size(); ++k)
      if (!std::isfinite(w[k]))
        throw InputError(f.path() + ": /particles/grains/angular_velocity/value: grain " + std::to_string(k / 3) +
                         " is not finite; expected finite numbers");
    std::copy(w.begin(), w.end(), s.w.data());
  }
  if (s.walls() > 0) {
    auto rw = frame("/particles/walls/position/value", s.walls(),
                    "the wall hemispheres of the scene's /geometry/walls/lattice");
    for (std::size_t k = 0; k < rw.size(); ++k)
      if (!std::isfinite(rw[k]))
        throw InputError(f.path() + ": /particles/walls/position/value: hemisphere " + std::to_string(k / 3) +
                         " is not finite; expected finite numbers");
    std::copy(rw.begin(), rw.end(), s.r.data() + 3 * ng);
  }
  return world;
}

}  // namespace granular
