// Uses the installed pcl_frontier: PCL's headers and libraries come through its target.
#include <pcl_frontier/filters/frontier_detection.h>
#include <pcl_frontier/filters/neighbour_count_filter.h>

#include <pcl/point_types.h>

#include <cstdio>

int
main ()
{
  // A 2 x 2 m grid at 0.1 m: its outer rings are the frontier, its middle is not.
  pcl::PointCloud<pcl::PointXYZ>::Ptr map (new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      map->push_back (pcl::PointXYZ (0.1f * i, 0.1f * j, 0.0f));
  pcl_frontier::FrontierDetection<pcl::PointXYZ> detector;
  detector.setInputCloud (map);
  detector.addFalsePositiveFilter (
    pcl::make_shared<pcl_frontier::NeighbourCountFilter<pcl::PointXYZ> > ());
  pcl::Indices frontiers;
  detector.filter (frontiers);
  bool centre = false;
  for (const auto i : frontiers)
    centre = centre || i == 10 * 20 + 10;
  std::printf ("%zu frontier points of %zu\n", frontiers.size (), map->size ());
  return (!frontiers.empty () && frontiers.size () < map->size () && !centre ? 0 : 1);
}
