#include "stride/motion/horizon.hpp"

#include <algorithm>
#include <cmath>

namespace stride::motion {

std::vector<Segment> segmentHorizon(const std::vector<SupportPhase>& phases,
                                    double max_segment_duration, double min_last_phase) {
  std::vector<Segment> segments;
  segmentHorizon(phases, max_segment_duration, min_last_phase, segments);
  return segments;
}

void segmentHorizon(const std::vector<SupportPhase>& phases, double max_segment_duration,
                    double min_last_phase, std::vector<Segment>& segments) {
  segments.clear();
  double t = 0.0;
  const int n_phases = static_cast<int>(phases.size());
  for (int p = 0; p < n_phases; ++p) {
    const double duration = phases[p].duration;
    if (!(duration > 1e-6)) continue;
    if (p == n_phases - 1 && p > 0 && duration < min_last_phase) break;
    const int n = std::max(1, static_cast<int>(std::ceil(duration / max_segment_duration - 1e-9)));
    for (int i = 0; i < n; ++i) {
      Segment s;
      s.start = t + duration * i / n;
      s.duration = duration / n;
      s.phase = p;
      s.flight = phases[p].polygon.empty();
      segments.push_back(s);
    }
    t += duration;
  }
}

std::vector<Sample> sampleHorizon(const std::vector<Segment>& segments, double sample_interval,
                                  double zmp_sample_interval) {
  std::vector<Sample> samples;
  sampleHorizon(segments, sample_interval, zmp_sample_interval, samples);
  return samples;
}

void sampleHorizon(const std::vector<Segment>& segments, double sample_interval,
                   double zmp_sample_interval, std::vector<Sample>& samples) {
  samples.clear();
  const int n = static_cast<int>(segments.size());
  for (int k = 0; k < n; ++k) {
    const Segment& seg = segments[k];
    const int intervals =
        std::max(2, static_cast<int>(std::ceil(seg.duration / sample_interval - 1e-9)));
    const int by_spacing =
        static_cast<int>(std::ceil(seg.duration / (intervals * zmp_sample_interval) - 1e-9));
    const int by_count = (kMinZmpSamplesPerSegment - 1 + intervals - 1) / intervals;
    const int refine = std::max({1, by_spacing, by_count});
    const int N = intervals * refine + 1;
    const bool flight_before = k > 0 && segments[k - 1].flight;
    const bool flight_after = k + 1 < n && segments[k + 1].flight;
    for (int j = 0; j < N; ++j) {
      Sample s;
      s.segment = k;
      s.t_local = seg.duration * j / (N - 1);
      s.t = seg.start + s.t_local;
      s.first_of_segment = j == 0;
      const bool coarse = j % refine == 0;
      s.cost = coarse && (j < N - 1 || k == n - 1);
      s.constraint = !seg.flight && !(j == 0 && flight_before) && !(j == N - 1 && flight_after);
      s.kinematic = coarse && s.constraint;
      s.share = 1.0 / refine;
      samples.push_back(s);
    }
  }
}

}  // namespace stride::motion
