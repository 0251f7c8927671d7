"""The system's constants as idl/contract.yaml states them (the C++ side generates its headers
from the same file, and idl/generate.py checks them there): component names, device boxes, the
stop order, vendors, QoS classes and the keys of one class."""

import os

import yaml

PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "idl",
                    "contract.yaml")


def _load():
    with open(PATH, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    keys = ("components", "device_boxes", "stop_order", "vendors", "qos_classes", "qos_keys")
    return {key: tuple(doc[key]) for key in keys}


_CONTRACT = _load()
COMPONENTS = _CONTRACT["components"]      # every system runs each of them once
DEVICE_BOXES = _CONTRACT["device_boxes"]  # emulated hardware, started beside its client
STOP_ORDER = _CONTRACT["stop_order"]      # imp_run's stop order: each component and box once
VENDORS = _CONTRACT["vendors"]            # DDS implementations a process can be given
QOS_CLASSES = _CONTRACT["qos_classes"]    # stream classes of the QoS file
QOS_KEYS = _CONTRACT["qos_keys"]          # keys of one stream class (runtime/qos_profile.cc)
