/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Trains LearnedFrontierScore and runs the selection rule of doc/real_scans.md ("A learned
// score"): leave one scene out over the simulated scenes (each held out in turn, the model
// trained on the scenes of the other families) and the development frames (each held out, the model trained on every
// simulated scene; the frames never train). For every held-out scene it prints the AUC / AP of
// the model and of every field of OrganizedStudy, then the rule's outcome, and with
// --write-weights the weights header of the model trained on all simulated scenes.
//
// Usage: train_frontier_score [--write-weights FILE] [--cache DIR] SIM_SCENE ... --dev FRAME ...
//   (a scene: sim:SEED or a PCD file; FILE is written as FILE.partial, then renamed; with
//   --cache each scene's study is kept in DIR and read back on the next run, for one scene set)
#include "analysis_common.h"

#include <pcl_frontier/evaluation/frontier_score_trainer.h>
#include <pcl_frontier/evaluation/learned_frontier_score.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace
{
  /** What the rule needs from one scene: its training rows and every field's curve. */
  struct Scene
  {
      std::string name;
      /** The scene family: the FAMILY of sim:FAMILY:SEED, "table" for sim:SEED. */
      std::string family;
      bool simulated = true;
      std::vector<pcl_frontier::LearnedScoreFeatures> rows;
      std::vector<std::uint8_t> truth;
      std::vector<pcl_frontier::OrganizedStudyScore> fields;
      pcl_frontier::RocCurve learned;
  };

  bool
  studyScene (const std::string& name, Scene& scene);

  /** The file of \a scene's study in the cache \a dir ("/" and ":" replaced). */
  std::string
  cacheFile (const std::string& dir, const std::string& name)
  {
    std::string file = name;
    for (char& c : file)
      if (c == '/' || c == ':')
        c = '_';
    return (dir + "/" + file + ".bin");
  }

  template <typename T>
  void
  raw (std::fstream& io, bool write, T& value)
  {
    if (write)
      io.write (reinterpret_cast<const char*> (&value), sizeof (T));
    else
      io.read (reinterpret_cast<char*> (&value), sizeof (T));
  }

  /** Write (or read back) the rows, truth and fields' AUC and AP of \a scene. */
  bool
  cacheScene (const std::string& file, bool write, Scene& scene)
  {
    std::fstream io (file,
                     write ? std::ios::out | std::ios::binary : std::ios::in | std::ios::binary);
    if (!io)
      return (false);
    std::uint64_t rows = scene.rows.size (), fields = scene.fields.size ();
    raw (io, write, rows);
    raw (io, write, fields);
    scene.rows.resize (rows);
    scene.truth.resize (rows);
    scene.fields.resize (fields);
    for (std::uint64_t i = 0; i < rows && io; ++i)
    {
      raw (io, write, scene.rows[i]);
      raw (io, write, scene.truth[i]);
    }
    for (auto& field : scene.fields)
    {
      std::uint64_t length = field.name.size ();
      raw (io, write, length);
      field.name.resize (length);
      if (write)
        io.write (field.name.data (), static_cast<std::streamsize> (length));
      else
        io.read (&field.name[0], static_cast<std::streamsize> (length));
      raw (io, write, field.roc.auc);
      raw (io, write, field.roc.average_precision);
    }
    return (static_cast<bool> (io));
  }

  bool
  loadScene (const std::string& name, bool simulated, const std::string& cache, Scene& scene)
  {
    scene.name = analysis::shortName (name);
    scene.simulated = simulated;
    const std::size_t colon = name.find (':', 4);
    scene.family = colon == std::string::npos ? "table" : name.substr (4, colon - 4);
    if (!cache.empty () && cacheScene (cacheFile (cache, name), false, scene))
      return (true);
    if (!studyScene (name, scene))
      return (false);
    return (cache.empty () || cacheScene (cacheFile (cache, name), true, scene));
  }

  /** OrganizedStudy on the scene \a name: its rows, truth and fields. */
  bool
  studyScene (const std::string& name, Scene& scene)
  {
    analysis::Cloud::Ptr scan;
    pcl_frontier::OrganizedStudyResult result;
    scene.rows.clear ();
    if (!analysis::studyScan (name, scan, result))
      return (false);
    scene.truth = result.truth;
    scene.fields = result.rocs;
    for (const pcl_frontier::ConfidenceVariantScores& s : result.scores)
      scene.rows.push_back (pcl_frontier::learnedScoreFeatures (s));
    std::fprintf (stderr, "%s: %zu voxels\n", scene.name.c_str (), scene.rows.size ());
    return (true);
  }

  /** The model trained on every simulated scene except those of \a held_out's family (-1:
    * on all). */
  bool
  trainWithout (const std::vector<Scene>& scenes, int held_out,
                pcl_frontier::FrontierScoreTraining& training)
  {
    std::vector<pcl_frontier::LearnedScoreFeatures> rows;
    std::vector<std::uint8_t> labels;
    for (std::size_t j = 0; j < scenes.size (); ++j)
      if (scenes[j].simulated &&
          (held_out < 0 || scenes[j].family != scenes[static_cast<std::size_t> (held_out)].family))
      {
        rows.insert (rows.end (), scenes[j].rows.begin (), scenes[j].rows.end ());
        labels.insert (labels.end (), scenes[j].truth.begin (), scenes[j].truth.end ());
      }
    return (pcl_frontier::FrontierScoreTrainer ().train (rows, labels, training));
  }

  pcl_frontier::RocCurve
  evaluate (const pcl_frontier::LearnedFrontierScore& model, const Scene& scene)
  {
    std::vector<float> logits;
    for (const auto& row : scene.rows)
      logits.push_back (static_cast<float> (model.logit (row)));
    return (pcl_frontier::computeRoc (logits, scene.truth));
  }

  void
  printTable (const std::vector<Scene>& scenes)
  {
    std::printf ("| scene | voxels / frontiers | **learned**");
    for (const auto& field : scenes.front ().fields)
      std::printf (" | %s", field.name.c_str ());
    std::printf (" |\n|---|---|---");
    for (std::size_t k = 0; k < scenes.front ().fields.size (); ++k)
      std::printf ("|---");
    std::printf ("|\n");
    for (const Scene& s : scenes)
    {
      std::size_t positives = 0;
      for (const auto label : s.truth)
        positives += label;
      std::printf ("| %s%s | %zu / %zu | **%s**", s.name.c_str (), s.simulated ? "" : " (real)",
                   s.truth.size (), positives, analysis::aucAp (s.learned).c_str ());
      for (const auto& field : s.fields)
        std::printf (" | %s", analysis::aucAp (field.roc).c_str ());
      std::printf (" |\n");
    }
  }

  /** The rule: never below plain on any scene (AUC and AP), mean AUC and AP above every field. */
  bool
  checkRule (const std::vector<Scene>& scenes)
  {
    bool never_below = true;
    for (const Scene& s : scenes)
    {
      const auto& plain = s.fields.front ().roc;
      const bool ok =
        s.learned.auc >= plain.auc && s.learned.average_precision >= plain.average_precision;
      if (!ok)
        std::printf ("- below plain on %s\n", s.name.c_str ());
      never_below = never_below && ok;
    }
    const double n = static_cast<double> (scenes.size ());
    double auc = 0.0, ap = 0.0;
    for (const Scene& s : scenes)
    {
      auc += s.learned.auc / n;
      ap += s.learned.average_precision / n;
    }
    std::printf ("\n| mean over %zu held-out scenes | AUC | AP |\n|---|---|---|\n", scenes.size ());
    std::printf ("| **learned** | %.5f | %.5f |\n", auc, ap);
    bool beats = true;
    for (std::size_t k = 0; k < scenes.front ().fields.size (); ++k)
    {
      double field_auc = 0.0, field_ap = 0.0;
      for (const Scene& s : scenes)
      {
        field_auc += s.fields[k].roc.auc / n;
        field_ap += s.fields[k].roc.average_precision / n;
      }
      std::printf ("| %s | %.5f | %.5f |\n", scenes.front ().fields[k].name.c_str (), field_auc,
                   field_ap);
      beats = beats && auc > field_auc && ap > field_ap;
    }
    std::printf ("\nRule: never below plain on every scene: %s; mean AUC and AP above every "
                 "field: %s. **%s**\n",
                 never_below ? "yes" : "no", beats ? "yes" : "no",
                 never_below && beats ? "Adopted" : "Rejected");
    return (never_below && beats);
  }

  bool
  writeWeights (const std::string& path, const pcl_frontier::LearnedFrontierScore& model)
  {
    const std::string partial = path + ".partial";
    {
      std::ofstream out (partial);
      out << pcl_frontier::FrontierScoreTrainer::formatWeights (model);
      if (!out)
        return (false);
    }
    return (std::rename (partial.c_str (), path.c_str ()) == 0);
  }
} // namespace

int
main (int argc, char** argv)
{
  std::vector<Scene> scenes;
  std::string weights_path, cache;
  bool simulated = true;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--dev")
      simulated = false;
    else if (arg == "--write-weights" && a + 1 < argc)
      weights_path = argv[++a];
    else if (arg == "--cache" && a + 1 < argc)
      cache = argv[++a];
    else
    {
      scenes.emplace_back ();
      if (!loadScene (arg, simulated, cache, scenes.back ()))
      {
        std::fprintf (stderr, "train_frontier_score: cannot study %s\n", arg.c_str ());
        return (1);
      }
    }
  }
  if (scenes.empty ())
  {
    std::fprintf (stderr, "usage: train_frontier_score [--write-weights FILE] SIM_SCENE ... "
                          "--dev FRAME ...\n");
    return (1);
  }
  pcl_frontier::FrontierScoreTraining all;
  if (!trainWithout (scenes, -1, all))
    return (1);
  for (std::size_t j = 0; j < scenes.size (); ++j)
  {
    pcl_frontier::FrontierScoreTraining fold;
    if (scenes[j].simulated && !trainWithout (scenes, static_cast<int> (j), fold))
      return (1);
    scenes[j].learned = evaluate (scenes[j].simulated ? fold.model : all.model, scenes[j]);
    std::fprintf (stderr, "%s held out: %zu Newton steps\n", scenes[j].name.c_str (),
                  (scenes[j].simulated ? fold : all).loss.size () - 1);
  }
  std::printf ("## Leave one scene out: AUC / AP on each held-out scene\n\n");
  printTable (scenes);
  std::printf ("\n");
  checkRule (scenes);
  std::printf ("\n## The model trained on all simulated scenes\n\n%zu Newton steps, loss %.6f -> "
               "%.6f, converged: %s. Weights (plain, projected, missing_area, anisotropy, "
               "angular_gap, open_ahead, ln N) and bias:",
               all.loss.size () - 1, all.loss.front (), all.loss.back (),
               all.converged ? "yes" : "no");
  for (const double w : all.model.getWeights ())
    std::printf (" %.6g", w);
  std::printf (" | %.6g\n", all.model.getBias ());
  if (!weights_path.empty () && !writeWeights (weights_path, all.model))
  {
    std::fprintf (stderr, "train_frontier_score: cannot write %s\n", weights_path.c_str ());
    return (1);
  }
  return (0);
}
