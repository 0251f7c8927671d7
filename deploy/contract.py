"""The system's constants as idl/contract.yaml states them (the C++ side generates its headers
from the same file): component names, vendors, QoS classes and the keys of one class."""

import os

import yaml

PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "idl",
                    "contract.yaml")


def _load():
    with open(PATH, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    return {key: tuple(doc[key]) for key in ("components", "vendors", "qos_classes", "qos_keys")}


_CONTRACT = _load()
COMPONENTS = _CONTRACT["components"]    # every system runs each of them once
VENDORS = _CONTRACT["vendors"]          # DDS implementations a process can be given
QOS_CLASSES = _CONTRACT["qos_classes"]  # stream classes of the QoS file
QOS_KEYS = _CONTRACT["qos_keys"]        # keys of one stream class (runtime/qos_profile.cc)
