#include "wheelset/results/timeseries_writer.hpp"

#include <charconv>

namespace wheelset::io {

const std::string& timeseries_header() {
  static const std::string h =
      "t,x,y,psi,xdot,ydot,psidot,N_L,N_R,Fx_L,Fx_R,Fy_L,Fy_R,F_flange,YQ_L,YQ_R,SumY,P_L,P_R,"
      "yddot,xi_x_L,xi_x_R,xi_y_L,xi_y_R";
  return h;
}

TimeseriesWriter::TimeseriesWriter(const std::string& path) : file_(path) {
  file_.write(timeseries_header());
  file_.write("\n");
  line_.reserve(512);
}

void TimeseriesWriter::write(double t, const State& x, const Outputs& o) {
  const double values[] = {t,       x[X],     x[Y],     x[PSI],   x[XDOT],  x[YDOT],
                           x[PSIDOT], o.N[0], o.N[1],   o.Fx[0],  o.Fx[1],  o.Fy[0],
                           o.Fy[1], o.F_flange, o.YQ[0], o.YQ[1], o.SumY,   o.P[0],
                           o.P[1],  o.yddot,  o.xi_x[0], o.xi_x[1], o.xi_y[0], o.xi_y[1]};
  line_.clear();
  char buf[32];
  bool first = true;
  for (double v : values) {
    if (!first) line_.push_back(',');
    first = false;
    // shortest representation that reads back to the same double
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v + 0.0);  // + 0.0 turns -0 into 0
    line_.append(buf, end);
  }
  line_.push_back('\n');
  file_.write(line_);
  ++rows_;
}

}  // namespace wheelset::io
