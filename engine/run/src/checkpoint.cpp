#include "granular/checkpoint.hpp"

namespace granular {
namespace {

std::vector<double> flat(const Eigen::MatrixXd& m) { return std::vector<double>(m.data(), m.data() + m.size()); }

template <class M>
void unflat(const h5::File& f, const std::string& path, M& m) {
  auto v = h5::read<typename M::Scalar>(f, path);
  if (v.size() != static_cast<std::size_t>(m.size()))
    throw InputError(f.path() + ": " + path + ": wrong size; expected a checkpoint of this scene");
  std::copy(v.begin(), v.end(), m.data());
}

}  // namespace

void save_state(const h5::File& f, const State& s) {
  const std::string g = "/checkpoint/state/";
  h5::write(f, g + "r", flat(s.r));
  h5::write(f, g + "v", flat(s.v));
  h5::write(f, g + "w", flat(s.w));
  h5::write(f, g + "t", flat(s.t));
  h5::write(f, g + "image", std::vector<std::int32_t>(s.image.data(), s.image.data() + s.image.size()));
  h5::write(f, g + "counter", std::vector<std::uint64_t>(s.counter.begin(), s.counter.end()));
  h5::write(f, g + "last_collision", flat(s.last_collision));
  std::vector<std::int32_t> partner;
  std::vector<double> time;
  for (const auto& met : s.met)
    for (const State::Met& m : met) {
      partner.push_back(m.partner);
      time.push_back(m.time);
    }
  h5::write(f, g + "met_partner", partner);
  h5::write(f, g + "met_time", time);
}

void load_state(const h5::File& f, State& s) {
  const std::string g = "/checkpoint/state/";
  unflat(f, g + "r", s.r);
  unflat(f, g + "v", s.v);
  unflat(f, g + "w", s.w);
  unflat(f, g + "t", s.t);
  unflat(f, g + "image", s.image);
  auto c = h5::read<std::uint64_t>(f, g + "counter");
  if (c.size() != s.counter.size())
    throw InputError(f.path() + ": " + g + "counter: wrong size; expected a checkpoint of this scene");
  std::copy(c.begin(), c.end(), s.counter.begin());
  unflat(f, g + "last_collision", s.last_collision);
  const auto partner = h5::read<std::int32_t>(f, g + "met_partner");
  const auto time = h5::read<double>(f, g + "met_time");
  const std::size_t n = s.met.size() * State::kRemembered;
  if (partner.size() != n || time.size() != n)
    throw InputError(f.path() + ": " + g + "met_partner: wrong size; expected a checkpoint of this scene");
  for (std::size_t k = 0; k < n; ++k) s.met[k / State::kRemembered][k % State::kRemembered] = {partner[k], time[k]};
}

void save_log(const h5::File& f, const CollisionLog& log, const EngineStats& stats) {
  const std::string g = "/checkpoint/log/";
  h5::write(f, g + "counts",
            std::vector<std::uint64_t>{log.grain_grain, log.grain_wall, log.grain_plane, stats.events,
                                       stats.neighbourhood_updates, stats.stale, log.free_times.samples, log.repeats,
                                       log.impulses.samples, log.repeat_impulses.samples, log.repeat_free_times.samples,
                                       log.repeat_gaps.samples});
  h5::write(
      f, g + "sums",
      std::vector<double>{log.virial, log.wall_momentum[0].x(), log.wall_momentum[0].y(), log.wall_momentum[0].z(),
                          log.wall_momentum[1].x(), log.wall_momentum[1].y(), log.wall_momentum[1].z(),
                          log.free_times.sum, log.dissipated, log.counted_virial, log.repeat_virial, log.impulses.sum,
                          log.repeat_impulses.sum, log.repeat_free_times.sum, log.repeat_gaps.sum});
  h5::write(f, g + "virial_tensor", std::vector<double>(log.virial_tensor.data(), log.virial_tensor.data() + 9));
  h5::write(f, g + "free_times", log.free_times.counts);
  h5::write(f, g + "impulses", log.impulses.counts);
  h5::write(f, g + "repeat_impulses", log.repeat_impulses.counts);
  h5::write(f, g + "repeat_free_times", log.repeat_free_times.counts);
  h5::write(f, g + "repeat_gaps", log.repeat_gaps.counts);
}

void load_log(const h5::File& f, CollisionLog& log, EngineStats& stats) {
  const std::string g = "/checkpoint/log/";
  auto c = h5::read<std::uint64_t>(f, g + "counts");
  auto s = h5::read<double>(f, g + "sums");
  log.grain_grain = c.at(0);
  log.grain_wall = c.at(1);
  log.grain_plane = c.at(2);
  stats.events = c.at(3);
  stats.neighbourhood_updates = c.at(4);
  stats.stale = c.at(5);
  log.free_times.samples = c.at(6);
  log.repeats = c.at(7);
  log.impulses.samples = c.at(8);
  log.repeat_impulses.samples = c.at(9);
  log.repeat_free_times.samples = c.at(10);
  log.repeat_gaps.samples = c.at(11);
  log.virial = s.at(0);
  log.wall_momentum[0] = Vec3(s.at(1), s.at(2), s.at(3));
  log.wall_momentum[1] = Vec3(s.at(4), s.at(5), s.at(6));
  log.free_times.sum = s.at(7);
  log.dissipated = s.at(8);
  log.counted_virial = s.at(9);
  log.repeat_virial = s.at(10);
  log.impulses.sum = s.at(11);
  log.repeat_impulses.sum = s.at(12);
  log.repeat_free_times.sum = s.at(13);
  log.repeat_gaps.sum = s.at(14);
  unflat(f, g + "virial_tensor", log.virial_tensor);
  log.free_times.counts = h5::read<std::uint64_t>(f, g + "free_times");
  log.impulses.counts = h5::read<std::uint64_t>(f, g + "impulses");
  log.repeat_impulses.counts = h5::read<std::uint64_t>(f, g + "repeat_impulses");
  log.repeat_free_times.counts = h5::read<std::uint64_t>(f, g + "repeat_free_times");
  log.repeat_gaps.counts = h5::read<std::uint64_t>(f, g + "repeat_gaps");
}

void save_neighbourhoods(const h5::File& f, const Neighbourhoods& near) {
  h5::write(f, "/checkpoint/neighbourhoods/centre", flat(near.centres()));
  h5::write(f, "/checkpoint/neighbourhoods/reach", flat(near.reaches()));
}

void load_neighbourhoods(const h5::File& f, Eigen::Matrix3Xd& centre, Eigen::VectorXd& reach) {
  unflat(f, "/checkpoint/neighbourhoods/centre", centre);
  unflat(f, "/checkpoint/neighbourhoods/reach", reach);
}

void save_events(const h5::File& f, const std::vector<Event>& events) {
  std::vector<double> time;
  std::vector<std::int64_t> partner, counter, kind;
  for (const Event& e : events) {
    time.push_back(e.time);
    partner.push_back(e.partner);
    counter.push_back(e.partner_counter);
    kind.push_back(static_cast<std::int64_t>(e.kind));
  }
  h5::write(f, "/checkpoint/events/time", time);
  h5::write(f, "/checkpoint/events/partner", partner);
  h5::write(f, "/checkpoint/events/partner_counter", counter);
  h5::write(f, "/checkpoint/events/kind", kind);
}

std::vector<Event> load_events(const h5::File& f) {
  auto time = h5::read<double>(f, "/checkpoint/events/time");
  auto partner = h5::read<std::int64_t>(f, "/checkpoint/events/partner");
  auto counter = h5::read<std::int64_t>(f, "/checkpoint/events/partner_counter");
  auto kind = h5::read<std::int64_t>(f, "/checkpoint/events/kind");
  std::vector<Event> events(time.size());
  for (std::size_t i = 0; i < time.size(); ++i)
    events[i] = Event{time[i], static_cast<std::int32_t>(partner[i]), static_cast<std::uint32_t>(counter[i]),
                      static_cast<EventKind>(kind[i])};
  return events;
}

}  // namespace granular
