<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS configuration template for flexvlm across real hosts.
     Copy it per host and replace
       @INTERFACE@  the network interface the DDS traffic must use (eth0, ens3, ...)
       @PEERS@      one <Peer address="..."/> per host running a server or client
                    (this host included), e.g. <Peer address="10.0.0.1"/>
     then point CYCLONEDDS_URI at it (systemd unit: Environment=CYCLONEDDS_URI=...).

     Why these settings (docs/SERVER.md, "DDS configuration"):
     - One named interface and no multicast: traffic goes only where it is
       meant to, discovery is by the unicast peer list.
     - A LoadsReply of a 4000-panel case is about 0.6 MB (gamma, dp, dCp,
       panel forces/points/normals, nodal forces). Cyclone reassembles it from
       fragments in the socket receive buffer; a buffer smaller than one reply
       makes every reply wait for retransmissions, so ask for 8 MB (the kernel
       caps it at net.core.rmem_max: raise that sysctl on the hosts too, e.g.
       sysctl -w net.core.rmem_max=8388608).
     - FragmentSize stays below the path MTU (1500 on most Ethernet: the
       default 1344 B payload keeps every fragment in one IP packet); with
       jumbo frames (MTU 9000) 8000 B cuts the packet count by 6.
     - WhcHigh: the writer keeps unacknowledged data up to this watermark
       before it throttles; above one reply so a reply is sent in one go.
     - MaxAutoParticipantIndex bounds the unicast discovery probes per peer:
       raise it if one host runs more than 60 DDS processes. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="@INTERFACE@"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>14720B</MaxMessageSize>
      <FragmentSize>1344B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        @PEERS@
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="8MB"/>
      <!-- Hard stop for absurd samples (dropped by DDS, no reply): above the
           server's own max_message_kb (64 MB default), which answers anything
           smaller with an error naming the limit. -->
      <MaxSampleSize>128MB</MaxSampleSize>
      <Watermarks><WhcHigh>4MB</WhcHigh></Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
