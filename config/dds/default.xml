<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile: Fast DDS's own defaults, as ROS 2 uses them — UDPv4 on every
     interface with multicast discovery (239.255.0.1), plus shared memory on one host.
     Reaches the machine's real network: not for tests or demos here (they run
     localhost-only). Use: export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/dds/default.xml -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="rtgnav_default" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>true</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
