// train_leader: trains the Dueling DQN leader (SPEC sections 4 and 7). Every hyperparameter of
// TrainSettings is a flag; the run's settings, logs, checkpoint and models go to --out.
#include <csignal>
#include <iostream>

#include "apps/cli.hpp"
#include "learning/runtime.hpp"
#include "learning/trainer.hpp"

int main(int argc, char** argv) {
  fb::configureTorchRuntime();
  namespace po = fb::cli::po;
  return fb::cli::run("train_leader", [&] {
    fb::TrainSettings s;
    std::string out = "runs/leader";
    bool resume = false;
    po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("out", po::value<std::string>(&out)->default_value(out), "output folder: settings.yaml, training.csv, validation.csv, diagnostics.csv, checkpoint.pt, model_best.pt, model_last.pt")
        ("resume", po::bool_switch(&resume), "continue from the checkpoint in --out");
    for (auto& f : fb::settingFields(s)) {
      std::visit([&](auto* p) {
        using T = std::decay_t<decltype(*p)>;
        if constexpr (std::is_same_v<T, bool>)
          desc.add_options()(f.name.c_str(), po::value<bool>(p)->default_value(*p)->implicit_value(true), f.doc.c_str());
        else desc.add_options()(f.name.c_str(), po::value<T>(p)->default_value(*p), f.doc.c_str());
      }, f.value);
    }
    const po::variables_map vm = fb::cli::parse(
        argc, argv, desc,
        "usage: train_leader --curriculum [--preset stable] [--episodes 40000] [--envs 12] [--seed 1] [--ablation NAME] [--out DIR] [--resume] [--max-minutes M]");
    fb::applyPreset(s, [&](const std::string& k) { return vm.count(k) && !vm[k].defaulted(); });
    std::signal(SIGINT, [](int) { fb::Trainer::requestStop(); });
    std::signal(SIGTERM, [](int) { fb::Trainer::requestStop(); });
    fb::Trainer trainer(s, out, resume);
    const fb::TrainSummary r = trainer.run();
    std::cout << "episodes " << r.episodes_done << (r.finished ? " (finished)" : " (stopped; resume with --resume)")
              << ", best validation score " << r.best_score << " at episode " << r.best_episode
              << ", last " << r.last_score << ", training time " << r.wall_s << " s\n";
    return 0;
  });
}
