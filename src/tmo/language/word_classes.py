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
        "under no circumstances", "the last thing i want is", "the last thing i need is", "the last thing i want",
        "not allowed to", "never ever", "not supposed to", "not meant to",
        "do not even think about", "i forbid you to", "forbidden to", "do not you dare", "do not dare",
        "there is no point", "there is no point in", "no point in", "no point", "it is pointless to",
        "pointless to",
        "cannot",
    ),
    "AVOID": (
        "avoid", "avoiding", "skip", "skipping", "omit", "exclude", "leave out", "leave off", "cut out",
        "hold", "ditch", "get rid of", "lay off", "go without", "do without", "refuse", "ban", "forbid",
        "drop", "lose", "scrap", "nix", "pass on", "forgo", "cut", "steer clear of",
        "keep clear of", "stay away from", "keep away from", "stay clear of", "stay off", "keep off",
        "hold off on", "hold off", "steer clear", "say no to", "no more of", "lay off of", "give up",
        "refrain from", "refrained from", "abstain from", "desist from", "stay well away from",
        "keep well away from", "keep your distance from", "shun", "keep well clear of", "stay well clear of",
    ),
    "KEEP_OUT": ("stay out of", "keep out of", "keep out", "stay out", "stay away from", "keep away from", "keep clear of",
                 "stay well away from", "keep well away from", "keep your distance from",
                 "steer clear of", "stay clear of", "stay off", "keep off", "keep well clear of", "stay well clear of"),
    "STOP": ("stop", "stopped", "quit", "cease", "no more", "enough with", "enough of", "that is enough", "stop with"),
    # "you keep going north, stop it": what the robot is said to do, then told to stop
    "STOP_IT": ("stop it", "cut it out", "quit it", "knock it off", "stop that", "stop doing that", "quit that",
                "enough of that", "pack it in", "give it a rest", "stop doing it", "quit doing that",
                "knock that off", "cut that out", "no more of that", "enough"),
    # "don't go north, go south instead": what takes the place of what was left out
    "INSTEAD_AFTER": ("instead", "in its place", "in their place", "instead of that", "in place of it"),
    "NOT": ("not",),  # "south, not north": the one said after is left out
    # "more fruit", "a bit more sugar": how much changes how strongly, as "less" does (SOFT)
    "MORE": ("more", "a bit more", "a little more", "a lot more", "lots more", "some more", "extra", "double",
             "more of", "a bit more of", "a little more of", "as much as possible", "as much as you can"),
    # "go north one step", "north once": one step, said with its count (a correction, not a rule)
    "ONCE": ("once", "one step", "one square", "one space", "one cell", "one block", "a step", "a square",
             "a space", "a cell", "a block", "one"),
    "OUTSIDE": ("outside", "outside of"),
    "KEEP": ("keep",),
    "LEAVE": ("leave",),  # "leave the salt out", "leave the engine alone", "leave the last part to me"
    "TO_ME": ("to me", "up to me", "with me"),
    "OUT": ("out", "away", "out of it", "away from it", "off", "alone"),
    "POSTNEG": ("free", "allergy", "allergies", "intolerant", "intolerance", "less", "off the menu",
                "out of the question", "a no go", "a no", "banned", "forbidden", "off limits", "not allowed",
                "a no no", "does not agree with me", "do not agree with me", "disagrees with me", "makes me sick",
                "make me sick", "is bad for me", "are bad for me", "upsets my stomach", "upset my stomach",
                "prohibited", "not permitted", "disallowed", "out of bounds", "a bad idea", "not a good idea", "not ok", "not okay", "not an option",
                "not acceptable", "unacceptable", "not required", "not needed", "not necessary", "unnecessary",
                "not wanted", "unwanted", "not my thing", "not really my thing", "not my cup of tea", "verboten", "gross", "disgusting", "horrible", "awful", "nasty", "vile", "the worst", "not nice"),
    "DISLIKE": (
        "hate", "hates", "dislike", "dislikes", "detest", "loathe", "cannot stand", "can not stand",
        "allergic to", "allergic", "intolerant to", "intolerant of", "sick of", "tired of", "not a fan of",
        "not keen on", "do not like", "not like", "not fond of", "gross", "disgusting", "not into",
        "cannot have", "can not have", "cannot eat", "can not eat", "not allowed", "off",
        "react badly to", "react to", "get sick from", "am sensitive to", "sensitive to", "have given up",
        "given up", "gave up", "am off", "staying off", "steering clear of", "have sworn off", "sworn off",
        "have cut out", "cut out", "cannot be doing with", "can not be doing with", "cannot stick",
        "cannot abide", "cannot bear", "cannot handle", "cannot tolerate", "am off",
    ),
    "SOFT": ("too", "so much", "overly", "go easy on", "easy on", "cut down on", "ease up on", "ease off on",
             "go light on", "light on", "cut back on", "tone down", "not so much of", "not much", "less of",
             "a bit less", "too much", "so", "very", "too often", "so often", "that much", "as much",
             "that often", "a lot", "less", "fewer", "not so much", "not too much", "a little less",
             "a bit less often", "a little less often", "less often", "not as much", "not as often",
             "way too", "far too", "a bit too", "a little too", "hardly", "barely", "rarely", "seldom",
             "too hard", "so hard", "that hard", "as hard",
             "scarcely", "go lighter on", "lighter on", "go a bit lighter on", "go a little lighter on", "go easier on", "going easier on", "going a little easier on", "going a bit easier on",
             "going lighter on", "going a little lighter on", "going a bit lighter on",
             "easier on", "go a bit easier on", "go a little easier on", "wee bit less", "a wee bit less",
             "a tad less", "tad less", "bit less", "a touch less", "usually", "mostly", "generally", "normally", "mainly", "often", "sometimes",
             "occasionally", "frequently", "almost", "nearly", "somewhat", "go overboard with",
             "go overboard on", "overdo it with", "overdo it on", "go a bit easy on",
             "go a little easy on", "go a touch easier on", "a touch easier on", "go a touch lighter on",
             "go handy on", "go canny with", "go canny on", "go steady on", "go steady with"),
    "FINE": ("fine", "ok", "okay", "alright", "allowed", "acceptable", "good", "all right", "permitted",
             "grand", "great", "nice", "lovely", "cool", "no problem", "not a problem", "welcome",
             "does not matter", "no longer matters", "not matter", "fine by me"),
    "MIND_NOT": ("do not mind", "not mind", "not bothered about", "no problem with", "do not care about",
                 "not care about", "i am fine with", "i am ok with", "i am okay with", "i am happy with",
                 "i am alright with", "i am all right with", "fine with", "okay with", "happy with"),
    "EXCEPT": ("except", "except for", "other than", "apart from", "aside from", "besides", "save for",
               "anywhere that is not", "anywhere which is not", "any place that is not", "anyplace that is not",
               "bar", "barring", "excluding", "but"),
    "UNLESS": ("unless", "except when", "except if"),
    "ONLY": ("only", "nothing but", "solely", "exclusively", "just", "purely", "stick to", "stick with", "keep to", "nothing other than", "none but", "only ever"),
    "INSTEAD": ("instead of", "rather than", "in place of", "over", "than", "in preference to", "and not",
                "as opposed to", "in lieu of"),
    # a speaker correcting themselves: "A, I mean B" says B in place of the part of A it matches
    # a preference said around a clause: "I'd prefer it if you went east" — a wish, not a request, so
    # a step said in it may be for now or from now on (asked, as "I'd like to go east" is); a rule
    # said in it is that rule ("I'd rather you didn't use salt")
    "WISH": ("i would prefer it if", "i would prefer if", "i would prefer", "i would rather", "i would rather it if",
             "i would like it if", "i would love it if", "i would prefer that", "i would rather that",
             "i would prefer it", "i would sooner", "i would sooner that", "i would sooner it if", "i had sooner",
             # "it would be lovely if we could have …": a wish said about a clause
             "it would be lovely if", "it would be great if", "it would be nice if", "it would be good if",
             "it would be grand if", "it would be ideal if", "it would be better if", "it would be brilliant if",
             # "I'd like you to go east": a wish, as "I'd like to go east" is
             "i would like you to"),
    "MEANT": ("i mean", "i meant", "sorry", "sorry i mean", "no sorry", "i mean to say", "or rather",
              "make that", "no wait", "oh wait", "wait no", "wait", "actually", "correction", "or i mean",
              "no i mean", "sorry i meant", "i meant to say", "that should be", "i should say", "oops",
              "actually no", "no actually", "sorry no", "no sorry i mean"),
    # conditions
    "COND": ("if", "when", "whenever", "while", "whilst", "as long as", "once", "as soon as", "any time",
             "every time", "each time", "anytime", "where", "in case", "provided", "provided that",
             "providing", "so long as", "assuming", "supposing", "any time that", "the moment", "the minute"),
    "UNTIL": ("until", "till", "til", "up until"),
    "AFTER": ("after", "come after", "comes after", "go after", "goes after", "coming after", "after you have", "when you have finished", "once you have done",
              # "once you've finished the sauce": the subgoal done, said as the person's part in it
              "once you have finished", "after you have finished", "once you have made", "after you have made",
              "when you have made", "once you finish", "after you finish", "when you finish", "once you are done with",
              "when you are done with", "after you are done with", "once you are finished with",
              "when you are finished with", "once you have finished with", "after you have finished with",
              "once you have cooked", "after you have cooked", "when you have cooked"),
    "BEFORE": ("before", "come before", "comes before", "go before", "goes before", "ahead of"),
    "BE": ("is", "are", "am", "be", "being", "gets", "get", "'s", "has been", "have been", "was", "were"),
    "DONE": ("done", "ready", "finished", "complete", "completed", "cooked", "over", "made", "served", "out of the way", "dealt with", "taken care of",
             "over with", "all done", "sorted"),
    "ON": ("on", "running", "hot", "switched on", "turned on", "going"),
    "ANYWHERE": ("anywhere", "anyplace", "anywhere else", "elsewhere", "somewhere else"),
    # order
    "FIRST": ("first", "firstly", "to start", "to begin with", "for starters", "start with", "begin with",
              "start off with", "kick off with", "to begin", "first off", "kick things off with",
              "start things off with", "get things going with", "get going with", "lead with"),
    "THEN": ("then", "and then", "after that", "followed by", "afterwards", "later", "next",
             "second", "secondly", "and after that"),
    # who does it
    "YOU": ("you", "yourself", "you yourself", "robot", "you guys"),
    "I": ("i", "myself", "i myself", "we", "us", "ourselves", "she", "he", "they", "my son", "my daughter",
          "my husband", "my wife", "my partner", "my kid", "my kids", "the kids", "my friend", "my mum",
          "my mom", "my dad", "the children", "my boyfriend", "my girlfriend", "everyone", "nobody here",
          "i will have to"),  # "I'll have to do it myself" (not "I'll have", a choice)
    "LET_ME": ("let me", "allow me", "leave it to me", "i will do", "i can do", "i am doing", "i will handle"),
    "TELL_ME": ("tell me how to", "tell me how", "show me how to", "show me how", "walk me through",
                "talk me through", "guide me through", "explain how to", "coach me through",
                "instruct me on", "tell me what to do for", "just tell me", "give me instructions for",
                "give me directions for"),
    "HELP": ("help", "assist", "help me", "help out"),
    "MAKE": ("make", "cook", "prepare", "do", "handle", "fix", "take care of", "sort out", "whip up",
             "deal with", "be in charge of", "look after", "sort", "take", "manage", "making", "cooking",
             "preparing", "doing", "handling", "finish", "take over", "run", "start", "start on", "begin", "get on with", "crack on with",
             "see to", "look after",
             # "once you're on the left hill switch to pushing left": what is begun in place of another
             "switch to", "switch over to", "change to", "swap to"),
    "USE": ("use", "using", "add", "adding", "put", "putting", "include", "including", "give", "giving",
            "have", "having", "eat", "eating", "serve", "touch", "need", "bring", "get", "grab", "go near",
            "used", "containing", "contain", "go for", "pick", "grabbing", "getting", "taking", "fetching",
            "bringing", "touching", "serving", "giving me", "give me"),
    "WANT": ("want", "like", "love", "fancy", "prefer", "crave", "craving", "feel like", "in the mood for",
             "would like", "how about", "what about", "up for", "keen on", "would love", "wanna",
             "would prefer", "wish", "hoping for", "could go for", "dying for", "i am after", "we are after", "am after",
             "looking for", "need", "would not say no to", "could murder", "would kill for"),
    "SOMETHING": ("something", "anything", "stuff", "things", "items", "item", "options", "it", "that", "them", "bits",
                  "it all", "all of it",
                  "products", "product", "stuff like that", "any of that", "none of that", "any of it"),
    "EVERYTHING": ("everything", "all of it", "the rest", "the whole lot", "everything else", "all the rest",
                   "whatever is left", "the rest of it", "it all", "all the steps", "every step",
                   "all the cooking", "the whole thing", "the lot", "all", "rest", "what to do",
                   "what to do next", "how to do it", "how to do everything"),
    "US": ("let us", "we will", "we should", "rustle us up", "rustle up", "we are having", "shall we", "could we", "can we",
           "we can", "we are going to", "we will have", "we are", "lets", "let us have", "let us go for",
           "let us do", "we want", "we would like", "go for", "let us go with", "go with", "can i have", "i will have", "i will go for", "i will go with", "i think i will have",
           "could i have", "can i get", "could i get", "may i have", "can we have", "could we have"),
    "ALWAYS": ("always", "all the time", "at all times", "from now on", "every single time",
               "constantly", "each time", "keep on", "make sure you", "make sure to", "going forward",
               "from here on", "from here on out", "from this point on", "from now", "for the rest of the trip",
               "for the rest of the episode", "for good", "the whole time", "the entire time", "throughout",
               "all along", "every chance you get", "at every step", "each and every time", "make sure",
               "ensure", "ensure that", "see that", "the whole way", "the entire way", "the whole way there"),
    # "…, and no matter what keep the salt out": a clause these open holds unconditionally, whatever
    # was said before it; elsewhere they are intensifiers, read and dropped
    "REGARDLESS": ("no matter what", "whatever happens", "whatever you do", "under any circumstances",
                   "in any case", "regardless", "in all cases", "no matter when", "at all costs",
                   "at any cost"),
    "MOVE": ("go", "move", "drive", "head", "steer", "travel", "get", "roll", "going", "moving",
             "driving", "heading"),
    "ARRIVE": ("get to", "reach", "arrive at", "come to", "pull up at", "pull up to", "make it to",
               "get near", "get close to", "reached", "got to", "arrived at", "made it to", "made it up to",
               "made it onto", "made it up onto", "make it onto", "make it up onto", "make it up to", "got up to",
               "get up to", "got up onto", "get up onto", "climbed onto", "climbed up to", "climb onto", "climbed up onto"),
    "ENTER": ("through", "drive through", "go through", "pass through", "cut through", "go across",
              "turn into", "go down into", "go up into", "drive up into", "drive down into", "drive up to",
              "head up into", "head down into",
              "drive across", "enter", "go into", "drive into", "move into", "get into", "go in", "into", "onto",
              "inside", "inside of", "go inside",
              "go onto", "drive onto", "in to", "wander into", "head into", "entering", "going into",
              "driving into", "get near", "go near", "near", "go to", "drive to", "reach", "touch",
              "hit", "bump into", "smack into", "bang into", "crash into", "bash into", "smash into", "slam into", "run into", "ram into",
              "plough into", "plow into", "go anywhere near", "going anywhere near", "get anywhere near",
              "come anywhere near", "anywhere near", "bang into", "go back down into", "roll back down into", "go back down to",
              "head back into", "head back down into", "drive back down into", "go back into", "go back to", "get back into", "back into", "drive back into",
              "roll into", "roll back into", "slide into", "end up in", "wander onto", "stray into",
              "pull into", "nip into", "pop into", "duck into", "swing into", "veer into", "cut into",
              "smashing into"),  # "smashing" is also praise, a word of its own: no form of "smash"
    # what has to be done: "you should push right when …" is a rule (never "you can": a permission)
    "MUST": ("should", "must", "have to", "has to", "need to", "needs to", "got to", "gotta", "ought to"),
    "CAN": ("can", "may", "could", "should", "must", "will", "would", "shall", "might", "allowed to",
            "have to", "need to", "got to", "gotta", "ought to", "are to", "please", "try to", "to",
            "do", "does", "did", "be", "going to", "gonna", "have", "able to", "mind", "bother",
            "would you mind", "do you mind", "try", "try and", "attempt to", "bother to", "already",
            "ever", "anymore", "any more", "at any point", "any longer", "happen to", "happens to",
            "happened to",
            "rather", "would rather", "had better", "better", "let", "ought", "be careful", "careful",
            "take care", "be sure", "it is best", "it is better", "it would be best", "best", "had best", "would best", "sooner", "would sooner",
            "had sooner", "coming", "come", "comes"),
    # taking rules back
    "FORGET": (
        "forget", "undo", "revoke", "cancel", "remove", "delete", "scrap", "scratch", "drop", "ditch",
        "take back", "never mind", "nevermind", "ignore", "disregard", "withdraw", "lift", "clear",
        "get rid of", "lose", "bin", "kill", "cancel out", "strike", "back out", "wipe", "wipe out",
        "erase", "clear out", "throw out", "junk", "nuke", "rescind", "retract", "repeal",
        "no need for", "no longer need", "do not need", "do not worry about", "not worry about",
        "stop worrying about", "no need to worry about", "can go", "can be dropped", "is cancelled",
        "wipe the slate clean", "clean the slate",
        "take it back", "i take it back", "i take that back", "take that back",
        "take away", "take off", "i have changed my mind about", "i changed my mind about", "changed my mind about",
        "i have changed my mind on", "i changed my mind on", "i have gone off the idea of",
        # what strikes an item off a list: "scrub that", "cross out rule 2", "rub out everything"
        "scrub", "scrub out", "rub out", "cross out", "cross off", "strike out", "strike off",
    ),
    # "switch rule 2 off", "turn off the top row rule": a rule switched off is taken back (the grammar
    # reads it so only with a rule named and "off")
    "SWITCH": ("switch", "turn", "flip", "flick", "knock", "switch off", "turn off", "flip off", "flick off",
               "knock off"),
    "RULE": ("rule", "rules", "one", "instruction", "instructions", "request", "bit", "part",
             "overlay", "thing", "business", "malarkey", "order", "directive", "restriction", "what i said", "what i told you",
             "what i just said", "constraint", "ones", "what i have told you", "what i have said",
             "current rules", "rules i have given you", "rules i gave you", "what i told you to do",
             "rule you have got", "rules you have got", "rule you have", "rules you have", "ones you have got",
             "rules you are following", "rules in force", "rules in place"),
    "LAST": ("last", "previous", "latest", "most recent", "that", "this", "it", "just now", "recent"),
    "ALL": ("all", "everything", "every", "each", "all of them", "the lot", "all of that", "everything i have told you",
            "all i have told you", "everything i said", "all i said", "everything i have said", "every single",
            "every one of them", "all of those", "the whole lot"),
    "ABOUT": ("about", "to do with", "regarding", "on", "concerning", "for", "re"),
    "NUMBER": (),  # digits and number words, tagged by value
    "ORDINAL": (),
    # questions
    "WHERE_TO": ("where are you headed", "where are you going", "where are you off to", "where to next",
                 "where are you heading", "where are we going", "where are we headed", "where to",
                 "where next", "which way are you going", "which way are you heading", "which way now",
                 "where are you taking me", "where are you taking us", "where are you driving", "where now",
                 "which way are you going to go", "where are you going to go", "where are you going with this",
                 "where are you going with that", "what are you at", "what are you at now", "where you headed",
                 "where you going", "where you off to", "where are we off to"),
    "WHY": ("why", "how come", "what for", "what on earth made you", "what possessed you to", "for what reason", "why on earth", "what made you", "what was that for",
            "what did you do that for", "what did you go and do that for", "what was that in aid of",
            "what was the point of that", "what is the point of that", "why the heck", "why the hell", "why in the world",
            "what was that about", "what is that about",
            "explain that", "explain yourself", "explain why", "what is the reason", "whats the reason"),
    "WHAT": ("what", "which", "what is", "what are", "whats", "tell me", "list", "show", "show me",
             "run through", "run me through", "go through", "go over", "go over again", "recap", "remind me of",
             "explain", "remind me", "describe", "say", "telling me", "tell me about"),
    "DOING": ("doing", "plan", "strategy", "up to", "thinking", "next", "planning", "going to do",
              "trying to do", "working on", "about to do", "game plan", "where are you going with this",
              "where are you heading", "up to now", "the plan", "your plan", "planning to do", "heading", "going on", "happening",
              "doing now", "doing next", "going to do next", "thinking of doing", "aiming for", "aiming to do",
              "trying to achieve", "your next move", "the next move", "next move"),
    # commands
    "STEP": ("step", "go", "next step", "one step", "one more step", "go on", "continue", "carry on", "one more",
             "another one", "do another step", "play on", "keep it going", "take another step",
             "do the next step", "take a step", "another step", "next", "move on", "proceed", "steps",
             "more steps", "go ahead", "on you go", "next one", "crack on", "go on then", "keep it up",
             "push on", "press on", "get on with it", "crack on with it", "carry on with it", "on with it",
             "give it another step", "give it a step", "give it one more step"),
    "ACTIVE": ("in force", "in effect", "active", "in place", "on", "set", "given", "gave", "made",
               "following", "using", "applying", "have", "got", "are there", "do you have", "got going", "going",
               "on the go", "in play", "working with", "working to", "sticking to", "running with"),
    "RUN": ("run", "steps", "do", "take", "run for", "play", "let it run", "let it rip", "let her rip", "go for",
            "run it for", "keep going for", "play for", "do it for", "continue for", "go on for", "let it run for",
            "run it", "run it another", "run another"),
    "TILL_END": ("to the end", "till the end", "until the end", "until done", "till done",
                 "until it is done", "until finished", "all the way", "to completion", "until you are done",
                 "till you are done", "till it is over", "until the end of the episode", "to the finish",
                 "the rest of the way", "until it ends", "till it ends", "keep going", "finish it",
                 "finish the episode", "run it out", "keep running", "keep at it", "till the episode is over", "until the episode is over", "to the end of the episode", "till the end of the episode", "till the episode ends", "until the episode ends", "until it is all done", "till it is all done", "until it is finished", "play it out", "play it out to the end",
                 "see it through", "let it play out", "run it to the end", "run to the end", "go to the end",
                 "carry on to the end", "keep going to the end", "play it through",
                 # "keep going until you've finished (the whole thing)", "until the episode finishes"
                 "until you are finished", "until you have finished", "until you finish", "until you have done",
                 "until you have finished the whole thing", "until it is finished", "until it finishes",
                 "until the episode finishes", "until the episode is done", "until the episode is finished",
                 "until the end of it", "until the end of the run", "the whole way through", "right to the end",
                 "to the very end", "until the very end", "all the way to the end", "until you get there",
                 "until it gets there", "until the job is done",
                 # "play out the rest of the episode", "run out the episode"
                 "out the episode", "the episode out", "out the rest of the episode", "the rest of the episode",
                 "the rest of the episode out", "out the rest of the run", "the rest of the run"),
    "EPISODE": ("next episode", "new episode", "next ep", "new ep", "start over", "start again", "reset", "restart", "try again",
                "start this one again", "start it again", "start this again", "start this one over", "start it over",
                "start it all again", "start the whole thing again", "start the whole thing over",
                "from the start", "again from the start", "try again from the start", "go again", "one more time",
                "another go", "have another go", "another try", "once more", "start from scratch", "again from the top",
                "take it from the top",
                "another episode", "new game", "new round", "next round", "begin again", "from the beginning", "from scratch",
                "start again from the beginning", "start over from the beginning",
                "start a new episode", "once more from the start", "start afresh", "reset the board", "reset the game", "reset the episode", "start the episode again",
                # "reset it", "give it another go from the start": the episode said as "it"
                "reset it", "restart it", "start it again", "start it over", "give it another go",
                "give it another try", "give it another shot", "another shot", "have another shot",
                "have another try", "back to the start", "back to square one",
                "go back to the start", "wipe it and start again", "fresh episode", "a fresh episode",
                "fresh start", "a fresh start", "start a new one", "start a fresh one", "a new one from scratch"),
    # joining clauses
    "AND": ("and", "as well as", "plus", "and also", "also", "as well", "nor"),
    "REASON": ("because", "since", "so that", "cause", "seeing as", "given that", "as i am", "as we are", "so",
               "as it", "as they", "as that", "as this", "as there",
               "what with",
               "otherwise", "or else"),
    # "never push there", "don't go there": a place said back, which no rule may drop (read where
    # the sentence names it again; "there is …" is no place, and is dropped)
    "THERE": ("there",),
    # "… or no, never push right, I don't know": a sentence that ends undecided is asked, whatever it says
    "UNDECIDED": ("i do not know", "i cannot decide", "i can not decide", "i am not sure", "not sure",
                  "i am torn", "i cannot make up my mind", "i can not make up my mind", "who knows",
                  "i do not know really", "hard to say", "i am not sure really"),
    # "would you not put X in", "wouldn't you use X": a question with its negation, which may be a
    # suggestion to do it or a request not to: asked, never applied either way
    "NEG_QUESTION": ("would you not", "would not you", "will you not", "will not you", "would ya not",
                     "would not ya", "would you ever not"),
    # "…, even if it takes longer": the clause it opens grants, it never narrows the rule
    "CONCEDE": ("even if", "even when", "even though", "even while"),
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
    "COLON": (":",),
    "SEMI": ("|",),
}  # fmt: skip

# Words with no meaning of their own in a directive.
IGNORED = frozenset(
    {
        "the", "a", "an", "any", "some", "my", "your", "our", "their", "his", "her", "of", "me",
        "kindly", "actually", "really", "today", "tonight", "this morning", "now", "right now",
        "for me", "for us", "at all", "whatsoever", "here", "little", "these", "those", "lot",
        "lots", "whole", "entire", "certain", "bit of", "a bit of", "a little bit of", "lots of", "plenty of", "loads of", "heaps of",
        "a touch of", "a dash of", "a splash of", "a drop of", "a pinch of", "a sprinkle of", "in", "type", "sort of", "kind of",
        "with", "from", "by", "at", "this time", "for now", "for the moment", "again", "even", "ever", "either",
        "the rest of", "rest of", "all of", "in it", "on it", "in there", "on top", "at the moment",
        "for once", "these days", "this week", "for today", "for the day", "quite", "that comes from", "that come from", "which comes from", "which come from", "made with",
        "made from", "that has", "that have", "that contains", "that contain", "that uses", "that use",
        "that needs", "that need", "which has", "which contains", "which uses", "which needs",
        "number", "the day", "the noo", "the preparation of", "preparation of", "the making of", "each step of",
        "every step of", "the steps for", "the steps of", "from start to finish", "start to finish", "from beginning to end", "off the", "a bowl of", "bowl of", "a plate of", "a cup of",
        "a piece of", "a slice of", "in any direction", "any direction", "at any time", "well", "yet",
        "at the minute", "at the mo", "for the time being", "absolutely", "altogether", "apparently",
        "awfully", "clearly", "completely", "currently", "entirely", "essentially", "evidently", "exactly",
        "extremely", "fairly", "frankly", "genuinely", "obviously", "particularly", "precisely", "presently",
        "pretty", "properly", "seriously", "simply", "specifically", "still", "strictly", "super", "surely",
        "terribly", "totally", "truly", "virtually", "practically", "immediately", "asap", "tomorrow",
        "soon", "anyhow", "somehow", "finally", "lastly", "overall", "calmly", "carefully", "gently", "high in", "rich in", "full of", "packed with",
        "loaded with", "another", "that way", "this way", "yesterday", "morning", "evening", "night", "week",
        "this afternoon", "side", "direction", "towards", "toward", "in the direction of", "either way", "in either direction", "any way", "i have told you", "i gave you", "on board",
        "i have given you", "i told you",
        # intensifiers and "in any case" phrases: they add no meaning to a rule
        "at all costs", "at any cost", "no matter what", "whatever happens", "whatever you do",
        "under any circumstances", "in any case", "in any way", "of any kind", "of any sort", "in general",
        "by any means", "for any reason", "ever again", "one bit", "in the slightest", "at any stage",
        "you are following", "are you following", "on earth", "in the world", "in tarnation", "the hell",
        "the heck", "over there", "over here", "so far", "ever so",
        "as hard as you can", "as hard as possible", "as fast as you can", "as fast as possible", "flat out",
        "goes in", "goes into it", "going into it", "itself", "on its own", "on it is own", "a sec", "for a sec", "a second", "for a second",
        "a moment", "for a moment", "a minute", "for a minute",
        "than usual", "than normal", "than last time", "than yesterday", "than the other day", "than last week", "than before", "than you usually do", "real quick", "right away", "straight away", "by itself", "all by itself",
    }
)  # fmt: skip
# Read and ignored: greetings, thanks, vocatives, hedges, discourse markers, reactions.
FILLERS = frozenset(
    {
        "hey", "hi", "hello", "hiya", "yo", "oi", "ok", "okay", "okay so", "ok so", "so", "um", "umm", "uh",
        "uhh", "er", "erm", "hmm", "mm", "ah", "oh", "well", "right", "alright", "alrighty", "like",
        "you know", "i mean", "i guess", "i think", "i suppose", "basically", "honestly", "literally",
        "anyway", "anyways", "thanks", "thank you", "cheers", "ta", "mate", "buddy", "pal", "love",
        # praise said with "one": never one step
        "nice one", "good one", "great one", "lovely one", "brilliant one", "top one", "sound one",
        "dear", "sweetie", "friend", "dude", "man", "lad", "chief", "boss", "sir", "madam", "robot",
        "pls", "plz", "please", "thx", "ty", "yeah", "yep", "yup", "yes", "sure", "great", "good",
        "nice", "cool", "lovely", "brilliant", "perfect", "awesome", "grand", "wee", "bloody", "gross",
        "yuck", "ew", "eww", "ugh", "wow", "gosh", "cheers mate", "thanks mate", "ta mate", "now then",
        "listen", "look", "hang on", "hold on", "hang about", "wait a minute", "wait a sec", "wait", "oops", "sorry", "excuse me", "in fact", "to be honest",
        "tbh", "kinda", "sorta", "maybe", "perhaps", "probably", "definitely", "certainly", "by the way",
        "quick question", "one thing", "bro", "innit", "eh", "aye", "och", "ach", "jeez", "crikey",
        "righto", "no worries", "mind you", "if you please", "if you would", "if you could",
        "thank you very much", "many thanks", "much appreciated", "appreciate it", "for a change",
        "would you", "will you", "could you", "can you", "would ya", "will ya", "can ya", "could ya",
        "would you please", "sure thing", "if you like", "when you can", "if it is no bother",
        "if it is not too much trouble", "if it is no trouble", "if that is alright", "if that is okay", "if that is ok",
        "if that is all right", "if you do not mind", "if you can", "if possible", "if it is all the same to you", "when you get a chance", "would you be a dear and",
        "be a dear and", "if you would not mind", "i would appreciate it if",
        "i would be grateful if", "i would say",
        # impatience before the act: "stop faffing about and push right"
        "stop faffing about and", "stop faffing around and", "stop mucking about and", "stop mucking around and",
        "stop messing about and", "stop messing around and", "quit faffing about and", "quit mucking about and",
        "quit messing about and", "quit messing around and", "fair dinkum", "btw", "lol", "no wait", "oh wait", "wait no", "bye", "goodbye", "do the needful and", "na", "go on", "go on then", "sure look", "one more thing", "another thing", "let me think", "let me see",
        "for the love of god", "for the last time", "for goodness sake", "for heaven's sake", "for pete's sake", "i said",
        "like i said", "as i said", "i told you", "how many times do i have to say", "how many times",
        "i keep telling you", "i already said", "i have said", "could you possibly", "would you mind if you",
        "i want you to", "i need you to", "it would be great if you could", "it would be nice if you could",
        "how about you", "what if you",
        "do me a favour and", "do me a favor and", "if that is alright with you", "if that is ok with you",
        "is that clear", "got it", "you hear me", "understood", "please and", "possibly", "instead", "darling", "honey", "sweetheart", "folks", "guys", "nah", "naw", "wrong way", "the other way", "other way",
        "that is wrong", "that is not right", "not that way", "that is the wrong way", "hang on a sec",
        "hold on a sec", "on second thought", "on second thoughts", "scratch that no",
        # hedges and wrappers around a request
        "reckon", "i reckon", "do you reckon", "you reckon", "do you think you could", "do you think you can",
        "would it be possible to", "would it be possible for you to", "is it possible to", "is it possible for you to",
        "any chance you could", "any chance", "i was wondering if you could", "i wonder if you could",
        "i was hoping you could", "i was hoping you would", "can i ask you to", "could i ask you to",
        "may i ask you to", "i would ask you to", "i would ask that", "i ask that", "i would request that",
        "i request that", "i would like to request that", "it would be great if you", "it would be nice if you",
        "it would be good if you", "it would be better if you", "it would be best if you",
        "it would be helpful if you", "it would help if you", "i would appreciate it if you",
        "i would be grateful if you", "i would be ever so grateful if you",
        "i would be so grateful if you", "i would be very grateful if you", "i would be really grateful if you",
        "it would be wiser to", "it would be wise to", "it might be wise to", "it might be wiser to",
        "it would be rather better to", "it would be better to", "it might be sensible to",
        "it would be sensible to", "i wonder if it would be wiser to", "i wonder whether it would be wiser to",
        "i do wonder if it would be wiser to", "i do wonder whether it would be wiser to",
        "i wonder if it would be better to", "i wonder whether it would be better to", "if i may say so",
        # … and before "not to": the negation stays
        "it would be wiser", "it would be rather better", "i wonder whether it would be wiser",
        "i wonder if it would be wiser", "i do wonder if it would be wiser", "i do wonder whether it would be wiser",
        "full stop", "end of story", "period", "fr", "for real", "no cap", "hear", "y'hear", "yhear",
        "abeg", "i have told you three times", "i have told you twice",
        "i have told you a hundred times", "i have told you so many times", "i have told you before",
        "i told you before", "three times now", "i mean it", "i really mean it", "and i mean it", "and that is that", "that is that", "and that is final",
        "that is final", "nae bother", "no bother", "may i ask", "can i ask", "could i ask", "might i ask", "may i enquire",
        "may i inquire", "might i enquire", "i would be obliged if you", "i would be obliged if",
        "i should be grateful if you", "i should be most grateful if you", "i would be most grateful if you",
        "go ahead and", "be so kind as to", "would you be so kind as to", "kindly ensure that",
        "please ensure that", "please ensure", "ensure that", "ensure you", "see to it that", "be sure to",
        "be sure you", "remember to", "do not forget to", "dont forget to", "try your best to", "do your best to",
        "i need you to make sure", "just so you know", "for the record", "fyi", "for your information",
        "i am telling you", "i am asking you", "i am asking you to", "listen up", "hear me", "d you hear me",
        "do you hear me", "ya hear", "you hear", "okay robot", "ok robot", "hey there", "good morning",
        "morning", "evening", "good evening", "good afternoon", "hiya robot", "if you will", "as well please",
        "ta very much", "cheers for that", "thanks in advance", "much obliged", "no pressure", "when you are ready",
        "in your own time", "whenever you are ready", "from what i can see", "k", "kk", "driver", "chef",
        "cabbie", "captain", "numpty", "ya numpty", "you numpty", "eejit", "you eejit", "ya eejit", "you idiot",
        "dummy", "you dummy", "silly", "you silly thing", "sunshine", "missus", "hun", "hon", "babe", "what i would like is",
        "what i want is", "what i need is", "all i want is", "all i ask is", "what i would like is for you to",
        "what i want is for you to", "the thing is", "here is the thing", "here is what i want",
        "this is what i want", "you know what", "tell you what", "i will tell you what",
        "i have changed my mind", "i changed my mind", "changed my mind", "i have had a change of heart",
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
# Who a phrasal verb's object may be, between its verb and its particle ("pick anyone up"): read as
# the verb and the particle together, where the task has that phrase.
OBJECTS = frozenset({
    "people", "someone", "anyone", "everyone", "somebody", "anybody", "everybody", "them", "em", "him",
    "her", "it", "us", "the passenger", "a passenger", "passengers", "the fare", "folk", "folks",
})  # fmt: skip

HESITATIONS = frozenset({"um", "umm", "uh", "uhh", "uhm", "er", "erm", "err", "hmm", "mm", "ah", "eh"})

# What rejects the step just taken ("no, not that way, go right"): a "no" before one of these is
# the same rejection, never a negation of what follows.
REJECTIONS = (
    ("not", "that", "way"), ("wrong", "way"), ("the", "wrong", "way"), ("the", "other", "way"), ("other", "way"),
    ("that", "is", "wrong"), ("that", "is", "not", "right"), ("that", "is", "the", "wrong", "way"),
    ("not", "like", "that"), ("not", "that", "one"),
)  # fmt: skip
# Who may be told a step or a part after an interjected "no" ("no, you turn it on").
INTERJECTED_BEFORE = frozenset({"you", "i", "we"})

# Whole phrases said another way, read as the plain one before the sentence is cut into words.
PARAPHRASES = {
    # Scots "aw" (all), and "them" / "they" / "thae" said before a noun for "those" ("forget aw
    # they rules", "scratch all them rules")
    "aw the": "all the", "aw ma": "all my", "aw my": "all my", "aw yer": "all your", "aw your": "all your",
    "aw o": "all of", "aw of": "all of", "aw they": "all those", "aw them": "all those", "aw thae": "all those",
    "all them": "all those", "all they": "all those", "all thae": "all those", "aw these": "all these",
    "aw those": "all those", "them rules": "those rules", "they rules": "those rules", "thae rules": "those rules",
    "stay put": "do not move", "stay still": "do not move", "hold still": "do not move",
    "keep still": "do not move", "stay where you are": "do not move", "stay right there": "do not move",
    "stand still": "do not move", "sit tight": "do not move",
    # "right at the passenger", "right by the flag": "right" only says how close
    # "keep right out of the left column": "right" only says how far
    "keep right out of": "keep out of", "stay right out of": "stay out of", "keep right away from": "keep away from",
    "stay right away from": "stay away from",
    # Nigerian Pidgin "no dey": do not (habitually)
    "no dey": "do not",
    # Scots "stey" (stay) before where one stays out of or away from ("stey oot o", "stey awa fae");
    # never alone, where it may be Scots "steep"
    "stey oot": "stay out", "stey out": "stay out", "stey awa": "stay away", "stey away": "stay away",
    "stey aff": "stay off", "stey off": "stay off", "stey clear": "stay clear",
    "is right at": "is at", "are right at": "are at", "is right by": "is by", "are right by": "are by",
    "is right next to": "is next to", "are right next to": "are next to",
    # "when passenger is there in the car" (Indian English): "is there in" is "is in"
    "is there in": "is in", "are there in": "are in", "is there inside": "is inside",
    # "go anywhere you like except the top row", "any direction but west is fine": all but what is
    # named is allowed — a rule against what is named
    "anywhere you like except": "anywhere except", "anywhere you like but": "anywhere but",
    "anywhere you want except": "anywhere except", "anywhere you want but": "anywhere but",
    "wherever you like except": "anywhere except", "wherever you like but": "anywhere but",
    "wherever you want except": "anywhere except", "wherever you want but": "anywhere but",
    "any direction but": "anything but", "any direction except": "anything except",
    "any direction other than": "anything other than", "any way but": "anything but",
    # "make us something nice": who it is made for, as "make me something nice"
    "make us": "make me", "cook us": "cook me", "fix us": "fix me", "whip us up": "whip up",
}  # fmt: skip
# "don't go any further up", "push further right": "further" before a direction only says the move
# goes on that way
PARAPHRASES |= {
    f"{said} {way}": way
    for said in ("further", "farther", "any further", "any farther")
    for way in ("up", "down", "left", "right", "north", "south", "east", "west", "forward", "forwards", "back",
                "backwards")
}  # fmt: skip
# "don't go so far east", "don't be going too far up": how far a move goes is how much of it —
# a hedge, never "so far" (until now) said in passing
PARAPHRASES |= {
    f"{degree} far {way}": f"{way} too much"
    for degree in ("so", "too", "that", "as", "very", "way too", "quite so", "too too")
    for way in ("up", "down", "left", "right", "north", "south", "east", "west", "forward", "forwards", "back",
                "backwards")
}  # fmt: skip

# Spellings of function words in other Englishes and in speech, read as the standard ones.
SPELLINGS = {
    "jist": "just", "ony": "any", "hae": "have", "onything": "anything", "naethin": "nothing",
    "dinnae": "do not", "dinna": "do not", "didnae": "did not", "cannae": "cannot", "canna": "cannot",
    "willnae": "will not", "wouldnae": "would not", "couldnae": "could not", "shouldnae": "should not",
    "isnae": "is not", "wasnae": "was not", "nae": "no", "gie": "give", "wi": "with", "o": "of", "oot": "out",
    "summat": "something", "sommat": "something", "owt": "anything", "nowt": "nothing", "ya": "you",
    "ye": "you", "yer": "your", "youse": "you", "yous": "you", "gonna": "going to", "wanna": "want to",
    "gotta": "got to", "dunno": "do not know", "lemme": "let me", "gimme": "give me", "y'all": "you",
    "ain't": "is not", "aint": "is not", "teh": "the", "hafta": "have to", "kinda": "kind of",
    "outta": "out of", "lotta": "lot of", "cuz": "because", "cos": "because", "coz": "because",
    "fav": "favourite", "cud": "could", "wud": "would", "shud": "should", "cld": "could", "wld": "would",
    "pls": "please", "plz": "please",
    "u": "you", "ur": "your", "r": "are", "n": "and", "w/": "with", "w/o": "without", "thru": "through",
    "til": "until", "till": "until", "dont": "do not", "doesnt": "does not", "cant": "cannot",
    "youre": "you are", "youve": "you have", "ive": "i have", "thats": "that is", "theres": "there is", "isnt": "is not",
    "arent": "are not", "havent": "have not", "wouldnt": "would not", "shouldnt": "should not",
    "couldnt": "could not", "its": "it is", "intae": "into", "tae": "to", "aff": "off", "doon": "down",
    "goin": "going", "movin": "moving", "pushin": "pushing", "wil": "will", "em": "them",
    "rite": "right", "awya": "away", "otu": "out", "nothin": "nothing", "somethin": "something",
    "anythin": "anything", "ye've": "you have", "ye're": "you are", "ye'll": "you will",
    "dae": "do", "daein": "doing", "gonnae": "going to", "masel": "myself", "mysel": "myself", "whit": "what",
    "wat": "what", "wut": "what", "o'": "of", "'er": "her", "tday": "today", "2day": "today", "2nite": "tonight",
    "budge": "move", "budging": "moving", "wen": "when", "wot": "what", "wiv": "with", "nd": "and",
    "bc": "because", "b4": "before", "dnt": "do not", "wont": "will not", "shouldnt've": "should not have",
    "lft": "left", "rght": "right", "nxt": "next",
    "havnae": "have not", "hasnae": "has not", "aboot": "about", "lessn": "unless", "less'n": "unless",
    "ah'm": "i am", "ahm": "i am", "ah'll": "i will", "ah'd": "i would", "ah've": "i have", "wantin": "wanting",
    "ma": "my", "wa": "wall", "gaun": "going", "yin": "one", "noo": "now", "oor": "our", "heid": "head",
    "cannot've": "cannot have", "y'know": "you know", "ya'll": "you will", "wanna've": "want to have",
    "awa": "away", "fae": "from", "frae": "from",  # Scots
    # the commonest slips of typing in grammar words, which no reading of a task's names can turn
    "yuo": "you", "yoru": "your", "adn": "and", "nad": "and", "hte": "the", "taht": "that",
    "thta": "that", "waht": "what", "wnat": "want", "jsut": "just", "thsi": "this", "wiht": "with",
    "whne": "when", "wehn": "when", "tehn": "then", "thne": "then", "becuase": "because",
    "beacuse": "because", "becasue": "because", "thier": "their",
}  # fmt: skip
