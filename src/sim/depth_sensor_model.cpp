/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl_frontier/sim/depth_sensor_model.h>
#include <pcl_frontier/common/parse.h>

namespace pcl_frontier
{
  DepthSensorModel
  DepthSensorModel::kinect ()
  {
    DepthSensorModel model;
    model.type = DepthSensorType::StructuredLight;
    model.min_depth = 0.5;
    model.max_depth = 6.0;
    model.max_incidence_deg = 80.0;
    model.min_albedo = 0.08;
    model.dropout_probability = 0.0001;
    model.flying_probability = 0.0;
    model.projector_shadow = true;
    model.disparity_noise = 0.042;
    model.noise_floor = 0.0004;
    model.depth_resolution = 0.001;
    model.margin_left = 0.014;
    model.margin_right = 0.052;
    model.margin_top = 0.033;
    model.margin_bottom = 0.017;
    return (model);
  }

  DepthSensorModel
  DepthSensorModel::timeOfFlight ()
  {
    DepthSensorModel model;
    model.type = DepthSensorType::TimeOfFlight;
    model.min_depth = 0.2;
    model.max_depth = 6.0;
    model.max_incidence_deg = 85.0;
    model.min_albedo = 0.02;
    model.dropout_probability = 0.0001;
    model.flying_probability = 0.5;
    return (model);
  }

  bool
  DepthSensorModel::valid () const
  {
    const auto probability = [] (double p)
    {
      return (p >= 0.0 && p <= 1.0);
    };
    const auto margin = [] (double m)
    {
      return (m >= 0.0 && m < 0.5);
    };
    return (min_depth >= 0.0 && max_depth > min_depth && max_incidence_deg > 0.0 &&
            max_incidence_deg <= 90.0 && probability (dropout_probability) &&
            probability (flying_probability) && min_albedo >= 0.0 && disparity_focal > 0.0 &&
            baseline > 0.0 && disparity_step >= 0.0 && disparity_noise >= 0.0 &&
            noise_floor >= 0.0 && depth_resolution >= 0.0 && noise_constant >= 0.0 &&
            noise_linear >= 0.0 && flying_jump >= 0.0 && margin (margin_left) &&
            margin (margin_right) && margin (margin_top) && margin (margin_bottom));
  }

  namespace
  {
    constexpr parse::EnumName<DepthSensorType> kDepthSensorNames[] = {
      {DepthSensorType::Ideal, "ideal"},
      {DepthSensorType::StructuredLight, "kinect"},
      {DepthSensorType::TimeOfFlight, "tof"}};
  } // namespace

  std::string
  depthSensorName (DepthSensorType type)
  {
    return (parse::enumName (kDepthSensorNames, type, "ideal"));
  }

  bool
  parseDepthSensor (const std::string& name, DepthSensorModel& model)
  {
    DepthSensorType type = DepthSensorType::Ideal;
    if (!parse::enumFromName (kDepthSensorNames, name, type))
      return (false);
    switch (type)
    {
      case DepthSensorType::StructuredLight:
        model = DepthSensorModel::kinect ();
        break;
      case DepthSensorType::TimeOfFlight:
        model = DepthSensorModel::timeOfFlight ();
        break;
      default:
        model = DepthSensorModel ();
    }
    return (true);
  }
} // namespace pcl_frontier
