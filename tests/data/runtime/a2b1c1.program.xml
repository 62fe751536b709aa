<?xml version="1.0" encoding="UTF-8"?>
<CRCLProgram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="CRCLProgramInstance.xsd">
  <InitCanon>
    <Name>a2b1c1</Name>
    <CommandID>1</CommandID>
  </InitCanon>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>2</CommandID>
    <Message>attach end effector</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="OpenToolChangerType">
    <CommandID>3</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>4</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>5</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>6</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.49991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="CloseToolChangerType">
    <CommandID>7</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>8</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>9</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>10</CommandID>
    <Message>take kit tray</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>11</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>1.5</X>
        <Y>1</Y>
        <Z>1.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>12</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>13</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>1.5</X>
        <Y>1</Y>
        <Z>0.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>14</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>15</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>16</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>1.5</X>
        <Y>1</Y>
        <Z>1.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>17</CommandID>
    <Message>put kit tray</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>18</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>4</X>
        <Y>1</Y>
        <Z>0.8</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>19</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>20</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4</X>
        <Y>1</Y>
        <Z>0.5</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>21</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>22</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4</X>
        <Y>1</Y>
        <Z>0.8</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>23</CommandID>
    <Message>create kit</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>24</CommandID>
    <Message>remove end effector</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>25</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>26</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>27</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.49991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="OpenToolChangerType">
    <CommandID>28</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>29</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>30</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>31</CommandID>
    <Message>attach end effector</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="OpenToolChangerType">
    <CommandID>32</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>33</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.75</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>34</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>35</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.75</X>
        <Y>1</Y>
        <Z>0.49991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="CloseToolChangerType">
    <CommandID>36</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>37</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>38</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.75</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>39</CommandID>
    <Message>look for part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>40</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>41</CommandID>
    <Message>take part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>42</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>7.61</X>
        <Y>1.02</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>43</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>44</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>45</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>7.61</X>
        <Y>1.02</Y>
        <Z>0.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>46</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>47</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>48</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>7.61</X>
        <Y>1.02</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>49</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>50</CommandID>
    <Message>put part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>51</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>4.14</X>
        <Y>1.07</Y>
        <Z>0.75</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>52</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>53</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>54</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4.14</X>
        <Y>1.07</Y>
        <Z>0.5</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>55</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>56</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>57</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4.14</X>
        <Y>1.07</Y>
        <Z>0.75</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>58</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>59</CommandID>
    <Message>look for part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>60</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>61</CommandID>
    <Message>take part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>62</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>6.42</X>
        <Y>1</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>63</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>64</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>65</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>6.42</X>
        <Y>1</Y>
        <Z>0.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>66</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>67</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>68</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>6.42</X>
        <Y>1</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>69</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>70</CommandID>
    <Message>put part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>71</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>4.14</X>
        <Y>0.93</Y>
        <Z>0.75</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>72</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>73</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>74</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4.14</X>
        <Y>0.93</Y>
        <Z>0.5</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>75</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>76</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>77</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4.14</X>
        <Y>0.93</Y>
        <Z>0.75</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>78</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>79</CommandID>
    <Message>look for part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>80</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>81</CommandID>
    <Message>take part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>82</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>5.659</X>
        <Y>0.9</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>83</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>84</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>85</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>5.659</X>
        <Y>0.9</Y>
        <Z>0.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>86</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>87</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>88</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>5.659</X>
        <Y>0.9</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>89</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>90</CommandID>
    <Message>put part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>91</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>3.86</X>
        <Y>1.07</Y>
        <Z>0.75</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>92</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>93</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>94</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>3.86</X>
        <Y>1.07</Y>
        <Z>0.5</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>95</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>96</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>97</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>3.86</X>
        <Y>1.07</Y>
        <Z>0.75</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>98</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>99</CommandID>
    <Message>look for part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>100</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>101</CommandID>
    <Message>take part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>102</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>5.659</X>
        <Y>1.1</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>103</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>104</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>105</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>5.659</X>
        <Y>1.1</Y>
        <Z>0.0001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>106</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>107</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>108</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>5.659</X>
        <Y>1.1</Y>
        <Z>0.2501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>109</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>110</CommandID>
    <Message>put part</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>111</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>3.86</X>
        <Y>0.93</Y>
        <Z>0.7501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>112</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>113</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>114</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>3.86</X>
        <Y>0.93</Y>
        <Z>0.5001</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>115</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>116</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>117</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>3.86</X>
        <Y>0.93</Y>
        <Z>0.7501</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>118</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>1</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>119</CommandID>
    <Message>remove end effector</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>120</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.75</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>121</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>122</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.75</X>
        <Y>1</Y>
        <Z>0.49991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="OpenToolChangerType">
    <CommandID>123</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>124</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>125</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.75</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>126</CommandID>
    <Message>attach end effector</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="OpenToolChangerType">
    <CommandID>127</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>128</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>129</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>130</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.49991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="CloseToolChangerType">
    <CommandID>131</CommandID>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>132</CommandID>
    <DwellTime>0.5</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>133</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>8.25</X>
        <Y>1</Y>
        <Z>0.74991</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>134</CommandID>
    <Message>take kit</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>135</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>4</X>
        <Y>1</Y>
        <Z>0.8</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>136</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>137</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4</X>
        <Y>1</Y>
        <Z>0.5</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>138</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>139</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>140</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>4</X>
        <Y>1</Y>
        <Z>0.8</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>141</CommandID>
    <Message>put kit</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>142</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>2.5</X>
        <Y>1</Y>
        <Z>1</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>143</CommandID>
    <DwellTime>0.05</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>144</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>2.5</X>
        <Y>1</Y>
        <Z>0</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>145</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>146</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>2.5</X>
        <Y>1</Y>
        <Z>1</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <EndCanon>
    <CommandID>147</CommandID>
  </EndCanon>
</CRCLProgram>
