// Fig. 8: the optimized tree and the expanded neuron interconnection, as
// Graphviz graphs (docs/report.md).
#include <cmath>
#include <cstdio>

#include "core/files.hpp"
#include "report/figures.hpp"
#include "report/plot_util.hpp"

namespace quadevo::report {

namespace fs = std::filesystem;

namespace {

using plot::kLegColour;  // shared with the plots and the 3D replay

std::string w2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string signed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f", v);
  return buf;
}

std::string op_text(int op) { return op > 0 ? "+" : op < 0 ? "−" : "0"; }

std::string relation_text(LegRelation r) {
  switch (r) {
    case LegRelation::kSame: return "same leg";
    case LegRelation::kLateral: return "lateral leg";
    case LegRelation::kFrontBack: return "front-back leg";
    default: return "diagonal leg";
  }
}

std::string source_text(SensorSource s) {
  switch (s) {
    case SensorSource::kPitch: return "pitch";
    case SensorSource::kRoll: return "roll";
    case SensorSource::kOwnFoot: return "own foot";
    case SensorSource::kLateralFoot: return "lateral foot";
    case SensorSource::kFrontBackFoot: return "front-back foot";
    default: return "diagonal foot";
  }
}

std::string sensor_name(int s) {
  if (s == kPitch) return "pitch";
  if (s == kRoll) return "roll";
  return "foot P" + std::to_string(s - kContact0 + 1);
}

std::string q(const std::string& s) {  // a DOT string
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The tree's own data: one row per synapse of the leg's genome.
std::string fig8_tree_csv(const Genome& genome) {
  std::string csv = "joint,joint_name,neuron,op,kind,source,weight\n";
  for (int j = 0; j < genome.joint_count(); ++j) {
    const JointNode& jn = genome.joints[static_cast<std::size_t>(j)];
    for (std::size_t k = 0; k < jn.neurons.size(); ++k) {
      const NeuronNode& nn = jn.neurons[k];
      const std::string head = std::to_string(j + 1) + "," + evolved_joint_label(j) + "," + std::to_string(k) + "," +
                               (nn.op > 0 ? "+" : nn.op < 0 ? "-" : "0") + ",";
      if (nn.motor.empty() && nn.sensory.empty()) csv += head + "none,,\n";
      for (const MotorSynapse& s : nn.motor)
        csv += head + "motor," + csv_field(relation_text(s.leg) + " " + evolved_joint_label(s.joint) + " n" + std::to_string(s.neuron)) +
               "," + format_double(s.weight) + "\n";
      for (const SensorSynapse& s : nn.sensory)
        csv += head + "sensory," + csv_field(source_text(s.source)) + "," + format_double(s.weight) + "\n";
    }
  }
  return csv;
}

// Fig. 8 (a): the tree of one leg, as Bacterial Programming sees it.
Figure write_fig8_tree(const fs::path& dir, const Genome& genome) {
  Figure fig;
  fig.stem = "fig8_tree";
  fig.title = "Fig. 8 (a): the optimized tree (one leg's bacterium)";
  fig.graph = true;
  fig.caption =
      "The best bacterium as Bacterial Programming sees it: the root, its joint nodes (green, in the order hip-x, "
      "knee, hip-y, ankle) with each neuron's joint operator J, the neuron nodes (blue), and their synapses: motor "
      "synapses (black, from a neuron of the same, lateral, front-back or diagonal leg, weight w) and sensory "
      "synapses (red, weight m). Edge widths grow with the weight.";
  std::string d = "digraph tree {\n  graph [rankdir=TB, fontname=\"DejaVu Sans\", labelloc=t, fontsize=14, nodesep=0.12, ranksep=0.45, label=" +
                  q(fig.title) + "];\n  node [fontname=\"DejaVu Sans\", fontsize=10];\n  edge [fontname=\"DejaVu Sans\", fontsize=9];\n";
  d += "  root [shape=doublecircle, label=\"bacterium\\n(one leg)\"];\n";
  for (int j = 0; j < genome.joint_count(); ++j) {
    const JointNode& jn = genome.joints[static_cast<std::size_t>(j)];
    const std::string jid = "j" + std::to_string(j);
    d += "  " + jid + " [shape=box, style=\"rounded,filled\", fillcolor=\"#d9f0d3\", label=" +
         q("joint " + std::to_string(j + 1) + "\n" + evolved_joint_label(j) + "\n" + std::to_string(jn.neurons.size()) +
           (jn.neurons.size() == 1 ? " neuron" : " neurons")) + "];\n";
    d += "  root -> " + jid + ";\n";
    for (std::size_t k = 0; k < jn.neurons.size(); ++k) {
      const NeuronNode& nn = jn.neurons[k];
      const std::string nid = jid + "n" + std::to_string(k);
      d += "  " + nid + " [shape=circle, style=bold, color=\"#1f4e9c\", label=" +
           q("n" + std::to_string(k) + "\nJ = " + op_text(nn.op)) + "];\n";
      d += "  " + jid + " -> " + nid + " [label=" + q(op_text(nn.op)) + "];\n";
      for (std::size_t m = 0; m < nn.motor.size(); ++m) {
        const MotorSynapse& s = nn.motor[m];
        const std::string sid = nid + "m" + std::to_string(m);
        d += "  " + sid + " [shape=ellipse, fontsize=9, label=" +
             q(relation_text(s.leg) + "\n" + evolved_joint_label(s.joint) + " n" + std::to_string(s.neuron) + "\nw = " + w2(s.weight)) + "];\n";
        d += "  " + nid + " -> " + sid + " [color=black, penwidth=" + w2(0.6 + 0.6 * s.weight) + "];\n";
      }
      for (std::size_t m = 0; m < nn.sensory.size(); ++m) {
        const SensorSynapse& s = nn.sensory[m];
        const std::string sid = nid + "s" + std::to_string(m);
        d += "  " + sid + " [shape=ellipse, fontsize=9, color=\"#cc0000\", fontcolor=\"#cc0000\", label=" +
             q(source_text(s.source) + "\nm = " + signed2(s.weight)) + "];\n";
        d += "  " + nid + " -> " + sid + " [color=\"#cc0000\", penwidth=" + w2(0.6 + 2.4 * std::fabs(s.weight)) + "];\n";
      }
    }
  }
  d += "}\n";
  write_file_atomic(dir / (fig.stem + ".dot"), d);
  write_file_atomic(dir / "fig8_tree.csv", fig8_tree_csv(genome));
  fig.data_files = {"fig8_tree.csv"};
  return fig;
}

// Fig. 8 (b)'s nodes: the six sensory neurons, and per leg a cluster of its
// joint signals and the motor neurons that sum into them.
std::string network_nodes_dot(const Network& net) {
  std::string d;
  for (int s = 0; s < kSensors; ++s)
    d += "  s" + std::to_string(s) + " [shape=diamond, style=filled, fillcolor=\"#fde0dd\", color=\"#cc0000\", fontcolor=\"#cc0000\", label=" +
         q(sensor_name(s)) + "];\n";
  for (int leg = 0; leg < kLegs; ++leg) {
    d += "  subgraph cluster_leg" + std::to_string(leg) + " {\n    label=" + q(leg_label(leg)) + "; color=\"" +
         kLegColour[leg] + "\"; fontcolor=\"" + kLegColour[leg] + "\"; style=rounded;\n";
    for (int j = 0; j < net.evolved_joints; ++j) {
      const std::string jid = "J" + std::to_string(leg) + "_" + std::to_string(j);
      d += "    " + jid + " [shape=square, style=filled, fillcolor=\"#d9f0d3\", label=" +
           q("Θ " + evolved_joint_label(j)) + "];\n";
      const int b = net.joint_begin[static_cast<std::size_t>(leg * net.evolved_joints + j)];
      const int e = net.joint_begin[static_cast<std::size_t>(leg * net.evolved_joints + j + 1)];
      for (int i = b; i < e; ++i) {
        const std::string nid = std::string("n").append(std::to_string(i));  // not "n" + ...: GCC 12 -Wrestrict false positive
        d += "    " + nid + " [shape=circle, style=bold, color=\"#1f4e9c\", label=" +
             q(evolved_joint_label(j) + "\nn" + std::to_string(i - b) + " " + op_text(net.op[static_cast<std::size_t>(i)])) + "];\n";
        d += "    " + nid + " -> " + jid + " [style=dashed, color=\"#888888\", label=" +
             q(op_text(net.op[static_cast<std::size_t>(i)])) + "];\n";
      }
    }
    d += "  }\n";
  }
  return d;
}

// Fig. 8 (b)'s edges (every synapse, labelled with its weight when `labels`) and its CSV rows.
void network_edges(const Network& net, CouplingMode coupling, bool labels, std::string& d, std::string& csv) {
  for (int i = 0; i < net.neuron_count(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    for (int m = net.motor_begin[ui]; m < net.motor_begin[ui + 1]; ++m) {
      const auto um = static_cast<std::size_t>(m);
      const double w = net.motor_weight[um];
      d += "  n" + std::to_string(net.motor_src[um]) + " -> n" + std::to_string(i) + " [color=black, penwidth=" +
           w2(0.5 + 0.6 * std::fabs(w)) + (labels ? ", label=" + q(w2(w)) : std::string()) + "];\n";
      csv += "motor," + csv_field(net.neuron_name(i)) + "," + csv_field(net.neuron_name(net.motor_src[um])) + "," +
             format_double(w) + "," + format_double(coupling == CouplingMode::kInhibitory ? w : net.motor_gain[um]) + "\n";
    }
    for (int s = net.sensor_begin[ui]; s < net.sensor_begin[ui + 1]; ++s) {
      const auto us = static_cast<std::size_t>(s);
      const double w = net.sensor_weight[us];
      d += "  s" + std::to_string(net.sensor_src[us]) + " -> n" + std::to_string(i) + " [color=\"#cc0000\", fontcolor=\"#cc0000\", penwidth=" +
           w2(0.5 + 2.5 * std::fabs(w)) + (labels ? ", label=" + q(signed2(w)) : std::string()) + "];\n";
      csv += "sensory," + csv_field(net.neuron_name(i)) + "," + csv_field(sensor_name(net.sensor_src[us])) + "," +
             format_double(w) + "," + format_double(w) + "\n";
    }
  }
}

// Fig. 8 (b): the expanded network of all four legs.
Figure write_fig8_network(const fs::path& dir, const Network& net, CouplingMode coupling) {
  Figure fig;
  fig.stem = "fig8_network";
  fig.title = "Fig. 8 (b): the expanded neuron interconnection (four legs)";
  fig.graph = true;
  fig.data_files = {fig.stem + ".csv"};
  const bool labels = net.motor_synapse_count() + net.sensor_synapse_count() <= 80;
  fig.caption =
      "The network that the tree expands to (mirrored onto the four legs). Circles are motor neurons (with their "
      "joint operator J), green squares the joint-level signals Θ they sum into (eq. 4), red diamonds the six "
      "sensory neurons. Black arrows are motor synapses w<sub>ij</sub>, red arrows sensory synapses m<sub>il</sub> "
      "(the roll weight changes sign on the right legs); widths grow with |weight|" +
      std::string(labels ? ", labels give the weight." : "; labels are left out of a graph this dense (see the CSV).") +
      " Every synapse is listed in the CSV.";
  std::string d = "digraph network {\n  graph [rankdir=LR, fontname=\"DejaVu Sans\", labelloc=t, fontsize=14, nodesep=0.2, ranksep=0.8, newrank=true, label=" +
                  q(fig.title) + "];\n  node [fontname=\"DejaVu Sans\", fontsize=10];\n  edge [fontname=\"DejaVu Sans\", fontsize=8, arrowsize=0.6];\n";
  std::string csv = "kind,target,source,weight,gain\n";
  d += network_nodes_dot(net);
  network_edges(net, coupling, labels, d, csv);
  d += "}\n";
  write_file_atomic(dir / (fig.stem + ".dot"), d);
  write_file_atomic(dir / fig.data_files[0], csv);
  return fig;
}

}  // namespace

std::vector<Figure> write_fig8(const fs::path& dir, const Genome& genome, const Network& net, CouplingMode coupling) {
  return {write_fig8_tree(dir, genome), write_fig8_network(dir, net, coupling)};
}

}  // namespace quadevo::report
