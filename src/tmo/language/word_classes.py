"""The closed classes of words the directive grammar (directives.lark) is written over.

Each phrase belongs to one or more classes; the reader's tagger matches the longest phrase at
each point of a sentence and hands the grammar a token whose type is the set of its classes (a
word such as "drop" is both FORGET and AVOID; the grammar decides which by what follows). The
task's own words (its lexicon's concepts) are tagged the same way, as ACTION, THING, SUBGOAL,
REGION or CONDITION. Words in IGNORED carry no meaning of their own and are dropped; FILLERS
(greetings, thanks, vocatives, hedges, discourse markers) are read and ignored, and recorded as
such. Any other word is UNKNOWN.
"""

from __future__ import annotations

CLASSES: dict[str, tuple[str, ...]] = {
    # polarity
    "NEG": (
        "not", "no", "never", "none", "nothing", "without", "nor", "neither", "no more", "not any",
        "none of", "no longer", "not ever", "zero", "w/o", "minus", "sans", "not with",
    ),
    "AVOID": (
        "avoid", "avoiding", "skip", "skipping", "omit", "exclude", "leave out", "leave off", "cut out",
        "hold", "ditch", "get rid of", "lay off", "go without", "do without", "refuse", "ban", "forbid",
        "drop", "lose", "scrap", "nix", "pass on", "forgo", "cut", "steer clear of",
        "keep clear of", "stay away from", "keep away from", "stay clear of", "stay off", "keep off",
        "hold off on", "hold off", "steer clear", "say no to", "no more of", "lay off of", "give up",
    ),
    "KEEP_OUT": ("stay out of", "keep out of", "stay away from", "keep away from", "keep clear of",
                 "steer clear of", "stay clear of", "stay off", "keep off"),
    "STOP": ("stop", "quit", "cease", "no more"),
    "KEEP": ("keep",),
    "LEAVE": ("leave",),  # "leave the salt out", "leave the engine alone", "leave the last part to me"
    "TO_ME": ("to me", "up to me", "with me"),
    "OUT": ("out", "away", "out of it", "away from it", "off", "alone"),
    "POSTNEG": ("free", "allergy", "allergies", "intolerant", "intolerance", "less", "off the menu",
                "out of the question", "a no go", "a no", "banned", "forbidden", "off limits", "not allowed",
                "a no no"),
    "DISLIKE": (
        "hate", "hates", "dislike", "dislikes", "detest", "loathe", "cannot stand", "can not stand",
        "allergic to", "allergic", "intolerant to", "intolerant of", "sick of", "tired of", "not a fan of",
        "not keen on", "do not like", "not like", "not fond of", "gross", "disgusting", "not into",
        "cannot have", "can not have", "cannot eat", "can not eat", "not allowed", "off",
    ),
    "SOFT": ("too", "so much", "overly", "go easy on", "easy on", "cut down on", "not much", "less of",
             "a bit less", "too much", "so", "very", "too often", "so often", "that much", "as much",
             "that often", "a lot", "less", "fewer", "not so much", "not too much", "a little less",
             "a bit less often", "a little less often", "less often", "not as much", "not as often"),
    "FINE": ("fine", "ok", "okay", "alright", "allowed", "acceptable", "good", "all right", "permitted",
             "grand", "great", "nice", "lovely", "cool", "no problem", "not a problem", "welcome",
             "does not matter", "no longer matters", "not matter", "fine by me"),
    "MIND_NOT": ("do not mind", "not mind", "not bothered about", "no problem with", "do not care about",
                 "not care about"),
    "EXCEPT": ("except", "except for", "other than", "apart from", "aside from", "besides", "save for",
               "bar", "barring", "excluding", "but"),
    "UNLESS": ("unless", "except when", "except if", "only if"),
    "ONLY": ("only", "nothing but", "solely", "exclusively", "just", "purely", "stick to", "stick with", "keep to", "nothing other than", "none but", "only ever"),
    "INSTEAD": ("instead of", "rather than", "in place of"),
    # conditions
    "COND": ("if", "when", "whenever", "while", "whilst", "as long as", "once", "as soon as", "any time",
             "every time", "each time", "anytime", "where", "in case"),
    "UNTIL": ("until", "till", "til", "up until"),
    "AFTER": ("after", "come after", "comes after", "go after", "goes after", "coming after", "after you have", "when you have finished", "once you have done"),
    "BEFORE": ("before", "come before", "comes before", "go before", "goes before", "ahead of"),
    "BE": ("is", "are", "am", "be", "being", "gets", "get", "'s", "has been", "have been", "was", "were"),
    "DONE": ("done", "ready", "finished", "complete", "completed", "cooked", "over", "made", "served"),
    "ON": ("on", "running", "hot", "switched on", "turned on", "going"),
    "ANYWHERE": ("anywhere", "anyplace", "anywhere else", "elsewhere", "somewhere else"),
    # order
    "FIRST": ("first", "firstly", "to start", "to begin with", "for starters", "start with", "begin with",
              "start off with", "kick off with", "to begin", "first off"),
    "THEN": ("then", "and then", "after that", "followed by", "afterwards", "later", "next",
             "second", "secondly", "and after that"),
    # who does it
    "YOU": ("you", "yourself", "you yourself", "robot", "you guys"),
    "I": ("i", "myself", "i myself", "we", "us", "ourselves", "she", "he", "they", "my son", "my daughter",
          "my husband", "my wife", "my partner", "my kid", "my kids", "the kids", "my friend", "my mum",
          "my mom", "my dad", "the children", "my boyfriend", "my girlfriend", "everyone", "nobody here"),
    "LET_ME": ("let me", "allow me", "leave it to me", "i will do", "i can do", "i am doing", "i will handle"),
    "TELL_ME": ("tell me how to", "tell me how", "show me how to", "show me how", "walk me through",
                "talk me through", "guide me through", "explain how to", "coach me through",
                "instruct me on", "tell me what to do for", "just tell me", "give me instructions for",
                "give me directions for"),
    "HELP": ("help", "assist", "help me", "help out"),
    "MAKE": ("make", "cook", "prepare", "do", "handle", "fix", "take care of", "sort out", "whip up",
             "deal with", "be in charge of", "look after", "sort", "take", "manage", "making", "cooking",
             "preparing", "doing", "handling", "finish", "take over", "run", "start", "start on", "begin", "get on with", "crack on with"),
    "USE": ("use", "using", "add", "adding", "put", "putting", "include", "including", "give", "giving",
            "have", "having", "eat", "eating", "serve", "touch", "need", "bring", "get", "grab", "go near",
            "used", "containing", "contain", "go for", "pick", "grabbing", "getting", "taking", "fetching",
            "bringing", "touching", "serving", "giving me", "give me"),
    "WANT": ("want", "like", "love", "fancy", "prefer", "crave", "craving", "feel like", "in the mood for",
             "would like", "how about", "what about", "up for", "keen on", "would love", "wanna",
             "would prefer", "wish", "hoping for", "could go for", "dying for", "after", "i am after",
             "looking for", "need"),
    "SOMETHING": ("something", "anything", "stuff", "things", "items", "item", "options", "it", "that", "them", "bits",
                  "products", "product", "stuff like that", "any of that", "none of that", "any of it"),
    "EVERYTHING": ("everything", "all of it", "the rest", "it all", "all the steps", "every step",
                   "all the cooking", "the whole thing", "the lot", "all", "rest", "what to do",
                   "what to do next", "how to do it", "how to do everything"),
    "US": ("let us", "we will", "we should", "we are having", "shall we", "could we", "can we",
           "we can", "we are going to", "we will have", "we are", "lets", "let us have", "let us go for",
           "let us do", "we want", "we would like", "go for", "let us go with", "go with"),
    "ALWAYS": ("always", "all the time", "at all times", "from now on", "every single time",
               "constantly", "each time", "keep on", "make sure you", "make sure to"),
    "MOVE": ("go", "move", "drive", "head", "steer", "travel", "get", "roll", "going", "moving",
             "driving", "heading"),
    "ARRIVE": ("get to", "reach", "arrive at", "come to", "pull up at", "pull up to", "make it to",
               "get near", "get close to", "reached", "got to", "arrived at"),
    "ENTER": ("through", "drive through", "go through", "pass through", "cut through", "go across",
              "drive across", "enter", "go into", "drive into", "move into", "get into", "go in", "into", "onto",
              "go onto", "drive onto", "in to", "wander into", "head into", "entering", "going into",
              "driving into", "get near", "go near", "near", "go to", "drive to", "reach", "touch",
              "hit", "bump into", "crash into"),
    "CAN": ("can", "may", "could", "should", "must", "will", "would", "shall", "might", "allowed to",
            "have to", "need to", "got to", "gotta", "ought to", "are to", "please", "try to", "to",
            "do", "does", "did", "be", "going to", "gonna", "have", "able to", "mind", "bother",
            "would you mind", "do you mind", "try", "try and", "attempt to", "bother to", "already",
            "ever", "anymore", "any more", "at any point", "any longer",
            "rather", "would rather", "had better", "better"),
    # taking rules back
    "FORGET": (
        "forget", "undo", "revoke", "cancel", "remove", "delete", "scrap", "scratch", "drop", "ditch",
        "take back", "never mind", "nevermind", "ignore", "disregard", "withdraw", "lift", "clear",
        "get rid of", "lose", "bin", "kill", "cancel out", "strike", "back out", "wipe", "wipe out",
        "erase", "clear out", "throw out", "junk", "nuke",
        "no need for", "no longer need", "do not need", "do not worry about", "not worry about",
        "stop worrying about", "no need to worry about", "can go", "can be dropped", "is cancelled",
        "wipe the slate clean", "clean the slate",
    ),
    "RULE": ("rule", "rules", "one", "instruction", "instructions", "request", "bit", "part",
             "overlay", "thing", "order", "directive", "restriction", "what i said", "what i told you",
             "what i just said", "constraint", "ones"),
    "LAST": ("last", "previous", "latest", "most recent", "that", "this", "it", "just now", "recent"),
    "ALL": ("all", "everything", "every", "each", "all of them", "the lot", "all of that"),
    "ABOUT": ("about", "to do with", "regarding", "on", "concerning", "for", "re"),
    "NUMBER": (),  # digits and number words, tagged by value
    "ORDINAL": (),
    # questions
    "WHY": ("why", "how come", "what for", "for what reason", "why on earth"),
    "WHAT": ("what", "which", "what is", "what are", "whats", "tell me", "list", "show", "show me",
             "explain", "remind me", "describe", "say"),
    "DOING": ("doing", "plan", "strategy", "up to", "thinking", "next", "planning", "going to do",
              "trying to do", "working on", "about to do", "game plan", "where are you going with this",
              "where are you heading", "up to now", "the plan", "your plan", "planning to do"),
    # commands
    "STEP": ("step", "next step", "one step", "one more step", "go on", "continue", "carry on",
             "do the next step", "take a step", "another step", "next", "move on", "proceed", "steps",
             "more steps", "go ahead", "on you go", "next one"),
    "ACTIVE": ("in force", "in effect", "active", "in place", "on", "set", "given", "gave", "made",
               "following", "using", "applying", "have", "got", "are there", "do you have"),
    "RUN": ("run", "steps", "do", "take", "go", "run for", "play", "let it run"),
    "TILL_END": ("to the end", "till the end", "until the end", "until done", "till done",
                 "until it is done", "until finished", "all the way", "to completion", "until you are done",
                 "till you are done", "till it is over", "until the end of the episode", "to the finish",
                 "the rest of the way", "until it ends", "till it ends", "keep going", "finish it",
                 "finish the episode", "run it out", "keep running", "keep at it", "till the episode is over", "until the episode is over", "to the end of the episode", "till the end of the episode"),
    "EPISODE": ("next episode", "new episode", "start over", "start again", "reset", "restart",
                "another episode", "new game", "new round", "next round", "begin again", "from the beginning", "from scratch",
                "start again from the beginning", "start over from the beginning",
                "start a new episode", "once more from the start", "start afresh"),
    # joining clauses
    "AND": ("and", "as well as", "plus", "and also", "also", "as well", "nor"),
    "REASON": ("because", "since", "so that", "cause", "seeing as", "given that", "as i am", "as we are"),
    "YES": ("yes", "yeah", "yep", "please", "by all means", "sure"),
    "OR": ("or", "and or", "nor"),
    "BUT": ("but", "though", "although", "however", "whereas", "while", "except that"),
    "AGAIN": ("again", "once again", "back on", "after all"),
    "ELSE": ("else", "besides", "other", "more than that"),
    "AS_YOU_LIKE": ("all you like", "as much as you like", "as much as you want", "anywhere you like",
                    "wherever you like", "whatever you like", "however you like", "as you like",
                    "all you want", "anywhere you want", "whatever you want", "as you please", "you like",
                    "you want", "you please"),
    "MISS": ("a miss", "a rest", "a break", "the chop", "the boot", "a wide berth"),
    "GOOD": ("would be good", "would be nice", "would be grand", "would be great", "would be lovely",
             "would be perfect", "would be ideal", "would hit the spot", "hit the spot", "would go down well",
             "would go down a treat", "sounds good", "would be brilliant", "would be class", "would be smashing"),
    "COMMA": (",",),
    "SEMI": ("|",),
}  # fmt: skip

# Words with no meaning of their own in a directive.
IGNORED = frozenset(
    {
        "the", "a", "an", "any", "some", "my", "your", "our", "their", "his", "her", "of", "me",
        "kindly", "actually", "really", "today", "tonight", "this morning", "now", "right now",
        "for me", "for us", "at all", "whatsoever", "there", "here", "little", "these", "those", "lot",
        "lots", "whole", "entire", "certain", "bit of", "more", "in", "type", "sort of", "kind of",
        "with", "from", "by", "at", "this time", "for now", "for the moment", "again", "even", "ever", "either",
        "the rest of", "rest of", "all of", "in it", "on it", "in there", "on top", "at the moment",
        "for once", "these days", "this week", "for today", "for the day", "quite", "that comes from", "that come from", "which comes from", "which come from", "made with",
        "made from", "that has", "that have", "that contains", "that contain", "that uses", "that use",
        "that needs", "that need", "which has", "which contains", "which uses", "which needs",
        "number", "the day", "the noo", "off the", "a bowl of", "bowl of", "a plate of", "a cup of",
        "a piece of", "a slice of", "in any direction", "any direction", "at any time", "well", "yet",
        "at the minute", "at the mo", "for the time being",
    }
)  # fmt: skip
# Read and ignored: greetings, thanks, vocatives, hedges, discourse markers, reactions.
FILLERS = frozenset(
    {
        "hey", "hi", "hello", "hiya", "yo", "oi", "ok", "okay", "okay so", "ok so", "so", "um", "umm", "uh",
        "uhh", "er", "erm", "hmm", "mm", "ah", "oh", "well", "right", "alright", "alrighty", "like",
        "you know", "i mean", "i guess", "i think", "i suppose", "basically", "honestly", "literally",
        "anyway", "anyways", "thanks", "thank you", "cheers", "ta", "mate", "buddy", "pal", "love",
        "dear", "sweetie", "friend", "dude", "man", "lad", "chief", "boss", "sir", "madam", "robot",
        "pls", "plz", "please", "thx", "ty", "yeah", "yep", "yup", "yes", "sure", "great", "good",
        "nice", "cool", "lovely", "brilliant", "perfect", "awesome", "grand", "wee", "bloody", "gross",
        "yuck", "ew", "eww", "ugh", "wow", "gosh", "cheers mate", "thanks mate", "ta mate", "now then",
        "listen", "look", "hang on", "wait", "oops", "sorry", "excuse me", "in fact", "to be honest",
        "tbh", "kinda", "sorta", "maybe", "perhaps", "probably", "definitely", "certainly", "by the way",
        "quick question", "one thing", "bro", "innit", "eh", "aye", "och", "ach", "jeez", "crikey",
        "righto", "no worries", "mind you", "if you please", "if you would", "if you could",
        "thank you very much", "many thanks", "much appreciated", "appreciate it", "for a change",
        "would you", "will you", "could you", "can you", "would ya", "will ya", "can ya", "could ya",
        "would you please", "sure thing", "if you like", "when you can", "if it is no bother",
        "if it is not too much trouble", "if that is alright", "if that is okay", "if that is ok",
        "if that is all right", "if you do not mind", "if you can", "if possible", "if it is all the same to you", "when you get a chance", "would you be a dear and",
        "be a dear and", "if you would not mind", "i would appreciate it if",
        "i would be grateful if", "fair dinkum", "btw", "lol", "no wait", "oh wait", "wait no", "nah", "naw", "wrong way", "the other way", "other way",
        "that is wrong", "that is not right", "not that way", "that is the wrong way", "hang on a sec",
        "hold on a sec", "on second thought", "on second thoughts", "scratch that no",
    }
)  # fmt: skip

NUMBER_WORDS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
    "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20, "thirty": 30, "fifty": 50,
    "forty": 40, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90, "a dozen": 12, "dozen": 12,
    "a hundred": 100, "hundred": 100,
}  # fmt: skip
ORDINAL_WORDS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "1st": 1,
    "2nd": 2, "3rd": 3, "4th": 4, "5th": 5,
}  # fmt: skip

# Sounds of hesitation: never a word of a directive, wherever they fall.
HESITATIONS = frozenset({"um", "umm", "uh", "uhh", "uhm", "er", "erm", "err", "hmm", "mm", "ah", "eh"})

# Spellings of function words in other Englishes and in speech, read as the standard ones.
SPELLINGS = {
    "dinnae": "do not", "dinna": "do not", "didnae": "did not", "cannae": "cannot", "canna": "cannot",
    "willnae": "will not", "wouldnae": "would not", "couldnae": "could not", "shouldnae": "should not",
    "isnae": "is not", "wasnae": "was not", "nae": "no", "gie": "give", "wi": "with", "o": "of", "oot": "out",
    "summat": "something", "sommat": "something", "owt": "anything", "nowt": "nothing", "ya": "you",
    "ye": "you", "yer": "your", "youse": "you", "yous": "you", "gonna": "going to", "wanna": "want to",
    "gotta": "got to", "dunno": "do not know", "lemme": "let me", "gimme": "give me", "y'all": "you",
    "ain't": "is not", "aint": "is not", "teh": "the", "hafta": "have to", "kinda": "kind of",
    "outta": "out of", "lotta": "lot of", "cuz": "because", "cos": "because", "coz": "because",
    "fav": "favourite", "pls": "please", "plz": "please",
    "u": "you", "ur": "your", "r": "are", "n": "and", "w/": "with", "w/o": "without", "thru": "through",
    "til": "until", "till": "until", "dont": "do not", "doesnt": "does not", "cant": "cannot",
    "youre": "you are", "youve": "you have", "ive": "i have", "thats": "that is", "isnt": "is not",
    "arent": "are not", "havent": "have not", "wouldnt": "would not", "shouldnt": "should not",
    "couldnt": "could not", "its": "it is", "intae": "into", "tae": "to", "aff": "off", "doon": "down",
    "goin": "going", "movin": "moving", "pushin": "pushing", "wil": "will", "em": "them",
    "rite": "right", "awya": "away", "otu": "out", "nothin": "nothing", "somethin": "something",
    "anythin": "anything", "ye've": "you have", "ye're": "you are", "ye'll": "you will",
}  # fmt: skip
