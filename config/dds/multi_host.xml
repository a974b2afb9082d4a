<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS profile for a graph split across machines (rover and ground station) where
     multicast does not cross the link: unicast discovery to listed peers, plus the
     multicast default. Add one <locator> per host of the deployment, e.g.
       <locator><udpv4><address>ROVER_HOST_ADDRESS</address></udpv4></locator>
     (left out here so that loading the profile as shipped sends to no address).
     Use: export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/dds/multi_host.xml -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="rtgnav_multi_host" is_default_profile="true">
      <rtps>
        <builtin>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <useBuiltinTransports>true</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
