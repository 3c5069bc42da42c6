"""The kitchen's objects and their properties (paper §4.1, §4.3.2; shared kitchen facts)."""

from __future__ import annotations

INGREDIENTS = (
    "oats",
    "salt",
    "peanutbutter",
    "blueberry",
    "strawberry",
    "banana",
    "chocolatechips",
    "cocopuffs",
)
LIQUIDS = ("water", "milk")
PASTRIES = ("pie", "muffin", "roll", "jellypastry", "egg")
CONTAINERS = ("bowl", "pan", "measuringcup")
TOOLS = ("mixingspoon", "eatingspoon")
APPLIANCES = ("microwave", "stove", "sink")
TOPPINGS = ("peanutbutter", "blueberry", "strawberry", "banana", "chocolatechips")

# Everything movable starts in storage except the pan (on the stove) and the water (in the sink).
GATHERABLE = (*INGREDIENTS, "milk", *PASTRIES, "bowl", "measuringcup", "mixingspoon", "eatingspoon")

PROPERTIES: dict[str, tuple[str, ...]] = {
    "banana": ("fruity", "sweet", "healthy", "topping"),
    "strawberry": ("fruity", "sweet", "healthy", "topping"),
    "blueberry": ("fruity", "sweet", "healthy", "topping"),
    "peanutbutter": ("protein", "topping"),
    "chocolatechips": ("sweet", "dairy", "non_vegan", "topping"),
    "milk": ("dairy", "protein", "non_vegan", "quick"),
    "salt": ("sodium",),
    "cocopuffs": ("sweet", "gluten", "quick"),
    "egg": ("protein", "non_vegan", "healthy"),
    "pie": ("sweet", "gluten", "fruity"),
    "muffin": ("healthy", "gluten"),
    "roll": ("gluten", "bread"),
    "jellypastry": ("sweet", "gluten", "bread"),
}
DIET_PROPERTIES = (
    "sweet",
    "fruity",
    "dairy",
    "gluten",
    "non_vegan",
    "protein",
    "healthy",
    "bread",
    "sodium",
    "quick",
    "topping",
)

# Shelves of the storage, top to bottom ("don't use anything from the top shelf").
SHELVES: dict[str, tuple[str, ...]] = {
    "top": ("oats", "milk", "bowl"),
    "upper_middle": ("measuringcup", "jellypastry", "banana"),
    "middle": ("roll", "cocopuffs", "peanutbutter"),
    "lower_middle": ("blueberry", "strawberry", "pie"),
    "bottom": ("muffin", "egg", "chocolatechips"),
}

DISHES = ("oatmeal", "cereal", "pastry")
SUPPORT_TYPES = ("do", "say")
