// Uses the installed pcl_frontier::sim: OctoMap comes through its target.
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/sim/shape_generator.h>

#include <cstdio>

int
main ()
{
  // The method's 3 x 3 m plane: some of its points are frontiers, not all.
  pcl_frontier::ShapeGenerator generator;
  const pcl_frontier::LabelledCloud plane = generator.generate (pcl_frontier::Shape::Plane);
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (plane.cloud);
  pcl::Indices frontiers;
  detector.filter (frontiers);
  std::printf ("%zu frontier points of %zu\n", frontiers.size (), plane.cloud->size ());
  return (!frontiers.empty () && frontiers.size () < plane.cloud->size () ? 0 : 1);
}
