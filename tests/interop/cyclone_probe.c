/* A second DDS implementation on rtgnav's wire: Eclipse Cyclone DDS (what ROS 2's
 * rmw_cyclonedds uses), with types idlc generated from the same rosidl IDL the build makes
 * (renamed as ROS 2 names its DDS types, ros2_idl_for_cyclone.py).
 *
 *   cyclone_probe GOAL_X GOAL_Y
 *
 * Subscribes to rt/odom and rt/power/status and prints what it decodes, then publishes a
 * goal on rt/goal_pose (reliable, transient local: what the planner subscribes with) once
 * a reader matched. Exit 0 when all that happened, 1 on a timeout (the message says which). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "nav_msgs/msg/Odometry.h"
#include "rtgnav_msgs/msg/PowerStatus.h"

static int fail(const char* what) {
  fprintf(stderr, "cyclone_probe: %s\n", what);
  return 1;
}

/* Takes one sample from `reader` into `sample`, waiting up to timeout_s; 1 if it did. */
static int take_one(dds_entity_t reader, void* sample, double timeout_s) {
  void* samples[1] = {sample};
  dds_sample_info_t info;
  for (double waited = 0; waited < timeout_s; waited += 0.05) {
    if (dds_take(reader, samples, &info, 1, 1) > 0 && info.valid_data) return 1;
    dds_sleepfor(DDS_MSECS(50));
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: cyclone_probe GOAL_X GOAL_Y");
  const char* domain_text = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_text ? (dds_domainid_t)atoi(domain_text) : 0;
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("no participant (is CYCLONEDDS_URI valid?)");

  dds_qos_t* sensor = dds_create_qos(); /* as rtgnav's SensorDataQoS reader: best effort */
  dds_qset_reliability(sensor, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(sensor, DDS_HISTORY_KEEP_LAST, 5);
  dds_qos_t* reliable = dds_create_qos();
  dds_qset_reliability(reliable, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(reliable, DDS_HISTORY_KEEP_LAST, 10);
  dds_qos_t* latched = dds_create_qos();
  dds_qset_reliability(latched, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(latched, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(latched, DDS_HISTORY_KEEP_LAST, 1);

  const dds_entity_t odom_topic = dds_create_topic(participant, &nav_msgs_msg_dds__Odometry__desc, "rt/odom", NULL, NULL);
  const dds_entity_t status_topic =
      dds_create_topic(participant, &rtgnav_msgs_msg_dds__PowerStatus__desc, "rt/power/status", NULL, NULL);
  const dds_entity_t goal_topic =
      dds_create_topic(participant, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/goal_pose", NULL, NULL);
  const dds_entity_t odom_reader = dds_create_reader(participant, odom_topic, sensor, NULL);
  const dds_entity_t status_reader = dds_create_reader(participant, status_topic, reliable, NULL);
  const dds_entity_t goal_writer = dds_create_writer(participant, goal_topic, latched, NULL);
  if (odom_reader < 0 || status_reader < 0 || goal_writer < 0) return fail("could not create the readers and the writer");

  nav_msgs_msg_dds__Odometry_* odom = nav_msgs_msg_dds__Odometry___alloc();
  if (!take_one(odom_reader, odom, 30.0)) return fail("no rt/odom in 30 s");
  printf("odom: frame_id %s child_frame_id %s stamp %d.%09u x %.3f y %.3f z %.3f qw %.4f vx %.3f\n",
         odom->header.frame_id, odom->child_frame_id, odom->header.stamp.sec, odom->header.stamp.nanosec,
         odom->pose.pose.position.x, odom->pose.pose.position.y, odom->pose.pose.position.z, odom->pose.pose.orientation.w,
         odom->twist.twist.linear.x);
  rtgnav_msgs_msg_dds__PowerStatus_* status = rtgnav_msgs_msg_dds__PowerStatus___alloc();
  /* One from after the first power sample: before it power_budget reports the configured
     cap as stale (state 4, consumed 0 W), and a probe matched that early takes such one. */
  const dds_time_t status_deadline = dds_time() + DDS_SECS(30);
  do {
    const double left_s = (double)(status_deadline - dds_time()) / 1e9;
    if (left_s <= 0 || !take_one(status_reader, status, left_s)) return fail("no rt/power/status after a power sample in 30 s");
  } while (status->state == rtgnav_msgs_msg_dds__PowerStatus_Constants_STATE_STALE);
  printf("power_status: state %u available_w %.1f limit_w %.1f consumed_w %.1f battery_soc %.4f\n", status->state,
         status->available_w, status->limit_w, status->consumed_w, status->battery_soc);

  dds_publication_matched_status_t matched;
  for (double waited = 0;; waited += 0.05) {
    dds_get_publication_matched_status(goal_writer, &matched);
    if (matched.current_count > 0) break;
    if (waited > 30.0) return fail("no reader of rt/goal_pose matched in 30 s");
    dds_sleepfor(DDS_MSECS(50));
  }
  geometry_msgs_msg_dds__PoseStamped_ goal;
  memset(&goal, 0, sizeof(goal));
  goal.header.stamp = odom->header.stamp;
  goal.header.frame_id = "map";
  goal.pose.position.x = atof(argv[1]);
  goal.pose.position.y = atof(argv[2]);
  goal.pose.orientation.w = 1.0;
  if (dds_write(goal_writer, &goal) != DDS_RETCODE_OK) return fail("writing the goal failed");
  printf("goal_pose: sent (%.2f, %.2f) to %d reader(s)\n", goal.pose.position.x, goal.pose.position.y,
         (int)matched.current_count);
  fflush(stdout);
  dds_sleepfor(DDS_SECS(2)); /* let the reliable sample be acknowledged before the writer goes */
  nav_msgs_msg_dds__Odometry__free(odom, DDS_FREE_ALL);
  rtgnav_msgs_msg_dds__PowerStatus__free(status, DDS_FREE_ALL);
  dds_delete_qos(sensor);
  dds_delete_qos(reliable);
  dds_delete_qos(latched);
  dds_delete(participant);
  return 0;
}
