<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile: DDS traffic stays on this machine, as ROS_LOCALHOST_ONLY=1 makes it:
     UDPv4 on 127.0.0.1 only, plus shared memory between processes.
     Use: export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/dds/localhost_only.xml -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shared_memory</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="rtgnav_localhost_only" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shared_memory</transport_id>
          <transport_id>loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
