<!DOCTYPE module SYSTEM "module.dtd">

<module name="smc_nps_truth" dir="stabilization" task="core">
  <doc>
    <description>
      NPS only: sends SMC_NPS_TRUTH (conf/messages/smc_messages.xml): the
      stabilization setpoint, the state estimate, the simulator's true
      attitude and body rates, the height and the commands fed to the flight
      dynamics. Works with any stabilization (SMC, int_quat, INDI); the
      comparison flights of make nps-test log it. Compiles to nothing on the
      real aircraft (the makefile section is for the nps target only).
    </description>
  </doc>
  <header>
    <file name="smc_nps_truth.h"/>
  </header>
  <init fun="smc_nps_truth_init()"/>
  <makefile target="nps">
    <file name="smc_nps_truth.c"/>
  </makefile>
</module>
