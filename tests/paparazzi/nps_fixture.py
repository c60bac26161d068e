# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The NPS tests' shared fixture: the structure of Paparazzi's
simple_ardrone2.xml that the JSBSim model variants edit (test_nps_campaign.py,
test_nps_identify.py)."""

ROTOR = """    <force name="{r}_motor" frame="BODY" unit="LBS">
      <function>
        <product>
          <property>fcs/{r}_motor</property>
          <value> 0.35 </value>
        </product>
      </function>
    </force>
"""


def mini_model(rotors):
    """A JSBSim model with the mass balance and the rotor forces of the variant's edits."""
    props = "".join("    <property>fcs/%s_motor</property>\n" % r for r in rotors)
    forces = "".join(ROTOR.format(r=r) * 3 for r in rotors)   # lift and two couples per rotor
    return ("<fdm_config>\n  <mass_balance>\n    <ixx unit=\"SLUG*FT2\"> 0.005 </ixx>\n"
            "    <iyy unit=\"SLUG*FT2\"> 0.005 </iyy>\n    <izz unit=\"SLUG*FT2\"> 0.010 </izz>\n"
            "    <emptywt unit=\"KG\"> 0.4 </emptywt>\n    <location name=\"CG\" unit=\"M\">\n"
            "      <x> 0 </x>\n      <y> 0 </y>\n      <z> 0 </z>\n    </location>\n  </mass_balance>\n"
            "  <external_reactions>\n" + props + forces + "  </external_reactions>\n"
            "  <flight_control name=\"FGFCS\"/>\n</fdm_config>\n")
